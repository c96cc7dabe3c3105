# error: custom_glsl_missing.yaml:3:51: objects[0].shading.glsl: GLSL file not found: data/no_such_model.glsl
objects:
  - {mesh: sphere, shading: {model: custom, glsl: data/no_such_model.glsl}}
