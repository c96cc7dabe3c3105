# yaml-language-server: $schema=../docs/scene.schema.json
# The lecture's combo: the Gooch blend quantised by a cel ramp, plus outlines.
name: Cel + Gooch
camera: {position: [0.5, 1.6, 4.2], target: [0.1, 0.1, 0], fov: 40}
lights: [{type: directional, direction: [-1, -1.2, -0.6]}]
objects:
  - {name: teapot, mesh: meshes/teapot.obj, rotate: [0, 20, 0], material: {color: [0.85, 0.6, 0.4]}}
shading: {model: cel-gooch, ramp: {stops: [[0, 0.1], [0.45, 0.5], [0.75, 1.0]]}}
outline: {method: hull, width: 3, color: [0.12, 0.08, 0.1]}
render: {size: [480, 360], background: [1, 1, 1]}
