# error: missing_ramp_image.yaml:5:17: shading.ramp.image: image not found: data/ramp.png
objects: [{mesh: sphere}]
shading:
  model: cel
  ramp: {image: data/ramp.png}
