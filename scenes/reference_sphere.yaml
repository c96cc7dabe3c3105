# yaml-language-server: $schema=../docs/scene.schema.json
# The reference sphere of the tests and the bench: a finely tessellated unit sphere, one point
# light, per-fragment Blinn-Phong at 512x512.
name: Reference sphere
camera: {position: [0, 0, 3.5], target: [0, 0, 0], fov: 45}
lights:
  - {type: point, position: [2, 2, 3]}
objects:
  - {name: sphere, mesh: sphere, detail: 64, material: {color: [0.8, 0.3, 0.2], ka: 0.1, kd: 0.7, ks: 0.5, shininess: 32}}
shading: {model: blinn-phong, precision: fragment, space: world}
render: {size: [512, 512]}
