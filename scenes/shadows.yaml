# yaml-language-server: $schema=../docs/scene.schema.json
# Shadow maps (README "Shadows"): a directional light's orthographic map with the defaults, and a
# spot light's perspective map with every setting written out. Shadows are off unless asked for.
name: Shadows
camera: {position: [0, 4, 6.5], target: [0, 0.5, 0], fov: 45}
lights:
  - {type: directional, direction: [-0.6, -1, -0.3], intensity: 0.6, shadow: true}
  - type: spot
    position: [2.5, 4.5, 1.5]
    direction: [-0.5, -1, -0.3]
    inner: 25
    outer: 35
    intensity: 0.8
    color: [1, 0.85, 0.7]
    shadow: {filter: pcf, kernel: 5, resolution: 1024, bias: 0.5, slope_bias: 1, normal_offset: 1}
objects:
  - {name: ball, mesh: sphere, translate: [0, 1, 0], material: {color: [0.8, 0.3, 0.2]}}
  - {name: small, mesh: sphere, translate: [1.4, 0.4, 1], scale: 0.4, material: {color: [0.3, 0.7, 0.3]}}
  - {name: floor, mesh: plane, scale: 4, material: {color: [0.8, 0.8, 0.8], ks: 0.1}}
shading: {model: blinn-phong}
render: {size: [640, 480]}
