# yaml-language-server: $schema=../docs/scene.schema.json
# Outline method: hull, on the same teapot (see the README's outline sheet).
name: Outline hull
camera: {position: [0.5, 1.6, 4.2], target: [0.1, 0.1, 0], fov: 40}
lights: [{type: directional, direction: [-1, -1.2, -0.6]}]
objects:
  - {name: teapot, mesh: meshes/teapot.obj, rotate: [0, 20, 0], material: {color: [0.85, 0.6, 0.4]}}
shading: {model: cel, ramp: {steps: 3}}
outline: {method: hull, width: 3}
render: {size: [480, 360], background: [1, 1, 1], samples: 4}
