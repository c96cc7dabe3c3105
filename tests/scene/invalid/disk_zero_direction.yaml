# error: disk_zero_direction.yaml:4:29: lights[0].direction: must not be zero-length
objects: [{mesh: plane}]
lights:
  - {type: disk, direction: [0, 0, 0]}
