# error: uniform_undeclared.yaml:4:64: uniforms.u_tnit: u_tnit is not declared in data/tint_model.glsl
objects: [{mesh: sphere}]
shading: {model: custom, glsl: data/tint_model.glsl}
uniforms: {u_tint: [1, 0, 0], u_map: data/checker.png, u_tnit: 2}
