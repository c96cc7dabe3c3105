# error: rect_up_parallel.yaml:4:59: lights[0].up: must not be parallel to direction (the light's normal)
objects: [{mesh: plane}]
lights:
  - {type: rect, direction: [0, -1, 0], size: [1, 1], up: [0, 2, 0]}
