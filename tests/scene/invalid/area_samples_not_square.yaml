# error: area_samples_not_square.yaml:3:47: shading.area_samples: 20 is not a square (an n x n grid): 16 or 25
objects: [{mesh: plane}]
shading: {area_method: sampled, area_samples: 20}
