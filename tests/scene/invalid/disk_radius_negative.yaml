# error: disk_radius_negative.yaml:4:26: lights[0].radius: expected a number > 0, got -1
objects: [{mesh: plane}]
lights:
  - {type: disk, radius: -1}
