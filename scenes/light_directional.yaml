# yaml-language-server: $schema=../docs/scene.schema.json
# A directional light: the same ray everywhere, like the sun.
name: directional light
camera: {position: [0, 3, 6], target: [0, 0, 0], fov: 40}
lights:
  - {type: directional, direction: [-1, -2, -1], color: [1, 0.95, 0.8]}
objects:
  - {name: floor, mesh: plane, detail: 8, translate: [0, -0.5, 0], scale: 3, material: {color: [0.7, 0.7, 0.7], ks: 0.2}}
  - {name: ball, mesh: sphere, translate: [0, 0.25, 0], scale: 0.75, material: {color: [0.8, 0.3, 0.2]}}
shading: {model: blinn-phong}
render: {size: [512, 384]}
