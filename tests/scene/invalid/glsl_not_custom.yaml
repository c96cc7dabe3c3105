# error: glsl_not_custom.yaml:4:9: shading.glsl: applies to custom shading, not phong
objects: [{mesh: sphere}]
shading:
  glsl: data/flat_model.glsl
  model: phong
