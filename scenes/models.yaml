# yaml-language-server: $schema=../docs/scene.schema.json
# The four lighting models side by side, under the same light.
name: Lighting models
camera: {position: [0, 0, 7.5], target: [0, 0, 0], fov: 22}
lights:
  - {type: point, position: [-3, 4, 6]}
objects:
  - {name: lambert, translate: [-3.3, 0, 0], shading: {model: lambert}, material: {color: [0.8, 0.5, 0.2]}}
  - {name: half-lambert, translate: [-1.1, 0, 0], shading: {model: half-lambert}, material: {color: [0.8, 0.5, 0.2]}}
  - {name: phong, translate: [1.1, 0, 0], shading: {model: phong}, material: {color: [0.8, 0.5, 0.2]}}
  - {name: blinn-phong, translate: [3.3, 0, 0], shading: {model: blinn-phong}, material: {color: [0.8, 0.5, 0.2]}}
render: {size: [1024, 256]}
