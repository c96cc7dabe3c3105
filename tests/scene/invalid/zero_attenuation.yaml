# error: zero_attenuation.yaml:4:32: lights[0].attenuation: must not be all zero
objects: [{mesh: sphere}]
lights:
  - {type: point, attenuation: [0, 0, 0]}
