# yaml-language-server: $schema=../docs/scene.schema.json
# Wrap diffuse, your own model in custom_wrap.glsl: the light reaches past the terminator.
# Compare it with Blinn-Phong side by side:
#   lighthouse compare custom_wrap.yaml --vary shading.model=blinn-phong,custom
name: Custom model, wrap diffuse
camera: {position: [0, 0, 3.5], target: [0, 0, 0], fov: 45}
lights:
  - {type: point, position: [3, 1, 1]}
objects:
  - {name: sphere, mesh: sphere, detail: 64, material: {color: [0.8, 0.3, 0.2], ka: 0.05, kd: 0.8, ks: 0.3, shininess: 32}}
shading: {model: custom, glsl: custom_wrap.glsl, precision: fragment, space: world}
uniforms: {u_wrap: 0.6}
render: {size: [512, 512]}
