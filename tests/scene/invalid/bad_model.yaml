# error: bad_model.yaml:3:18: shading.model: 'phongg' is not one of lambert, half-lambert, phong, blinn-phong, cel, gooch, cel-gooch, physical, custom (did you mean 'phong'?)
objects: [{mesh: sphere}]
shading: {model: phongg}
