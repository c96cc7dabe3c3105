# error: rect_light_too_large.yaml:4:24: lights[0].size: its longer side is 1e+38 world units, over the limit of 1e+18: the shaders square lengths across the light in float32
objects: [{mesh: plane, rotate: [90, 0, 0]}]
lights:
  - {type: rect, size: [1e38, 2], position: [0, 0, 2], direction: [0, 0, -1], up: [0, 1, 0]}
