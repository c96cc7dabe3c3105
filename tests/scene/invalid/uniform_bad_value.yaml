# error: uniform_bad_value.yaml:4:20: uniforms.u_tint: a list of 5 values: a vector has 2 to 4 (vec2 to vec4)
objects: [{mesh: sphere}]
shading: {model: custom, glsl: data/flat_model.glsl}
uniforms: {u_tint: [1, 0, 0, 1, 1]}
