# error: rect_size_zero.yaml:4:25: lights[0].size[0]: expected a number > 0, got 0
objects: [{mesh: plane}]
lights:
  - {type: rect, size: [0, 1]}
