# error: two_ramps.yaml:5:9: shading.ramp: give one of steps, stops or image, not steps and image
objects: [{mesh: sphere}]
shading:
  model: cel
  ramp: {steps: 3, image: data/ramp.png}
