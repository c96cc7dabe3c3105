# error: negative_intensity.yaml:4:30: lights[0].intensity: expected a number >= 0, got -1
objects: [{mesh: sphere}]
lights:
  - {type: point, intensity: -1}
