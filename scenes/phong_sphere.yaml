# yaml-language-server: $schema=../docs/scene.schema.json
# The lecture's Phong reflection model: k_d N.L + k_s (V.R)^alpha + k_a, per fragment.
name: Phong sphere
camera: {position: [0, 0, 4], target: [0, 0, 0], fov: 40}
lights:
  - {type: point, position: [3, 3, 4]}
objects:
  - name: ball
    mesh: sphere
    detail: 48
    material: {color: [0.8, 0.25, 0.15], ka: 0.1, kd: 0.7, ks: 0.6, shininess: 32}
shading: {model: phong, precision: fragment}
render: {size: [512, 512]}
