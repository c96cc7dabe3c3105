# yaml-language-server: $schema=../docs/scene.schema.json
# A spot (area) light: only the surface inside the cone is lit, smoothly from inner to outer.
name: spot light
camera: {position: [0, 3, 6], target: [0, 0, 0], fov: 40}
lights:
  - {type: spot, position: [0, 3, 0], direction: [0, -1, 0], inner: 15, outer: 25, color: [1, 0.95, 0.8], intensity: 1.2}
objects:
  - {name: floor, mesh: plane, detail: 8, translate: [0, -0.5, 0], scale: 3, material: {color: [0.7, 0.7, 0.7], ks: 0.2}}
  - {name: ball, mesh: sphere, translate: [0, 0.25, 0], scale: 0.75, material: {color: [0.8, 0.3, 0.2]}}
shading: {model: blinn-phong}
render: {size: [512, 384]}
