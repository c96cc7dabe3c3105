# error: zero_direction.yaml:4:36: lights[0].direction: must not be zero-length
objects: [{mesh: sphere}]
lights:
  - {type: directional, direction: [0, 0, 0]}
