# error: uniform_wrong_type.yaml:5:24: objects[0].uniforms.u_tint: u_tint is a vec3 in data/tint_model.glsl: expected a list of 3 numbers, got [1, 0, 0, 1]
objects:
  - mesh: sphere
    shading: {model: custom, glsl: data/tint_model.glsl}
    uniforms: {u_tint: [1, 0, 0, 1], u_map: data/checker.png}
