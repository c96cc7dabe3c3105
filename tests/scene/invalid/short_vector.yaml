# error: short_vector.yaml:4:29: lights[0].position: expected a list of length 3, got [1, 2]
objects: [{mesh: sphere}]
lights:
  - {type: point, position: [1, 2]}
