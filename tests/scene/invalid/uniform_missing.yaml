# error: uniform_missing.yaml:4:11: uniforms: objects[0]: data/tint_model.glsl declares uniform vec3 u_tint, which the scene does not give: add it to uniforms: (or give it a default in the GLSL: uniform vec3 u_tint = ...;)
objects: [{mesh: sphere}]
shading: {model: custom, glsl: data/tint_model.glsl}
uniforms: {u_map: data/checker.png}
