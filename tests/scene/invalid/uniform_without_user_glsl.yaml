# error: uniform_without_user_glsl.yaml:3:20: uniforms.u_tint: u_tint is not declared in any GLSL of the scene (uniforms: are your own GLSL's: shading.glsl, --glsl or shaders:)
objects: [{mesh: sphere}]
uniforms: {u_tint: [1, 0, 0]}
