# error: cel_specular_not_cel.yaml:3:39: shading.cel_specular: applies to cel and cel-gooch shading, not phong
objects: [{mesh: sphere}]
shading: {model: phong, cel_specular: 0.5}
