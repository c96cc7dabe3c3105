# error: zero_spot_direction.yaml:4:29: lights[0].direction: must not be zero-length
objects: [{mesh: sphere}]
lights:
  - {type: spot, direction: [0, 0, 0]}
