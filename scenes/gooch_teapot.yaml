# yaml-language-server: $schema=../docs/scene.schema.json
# Gooch cool-to-warm shading (the paper's b = 0.4, y = 0.4, alpha = 0.2, beta = 0.6) on a
# teapot-like mesh file, with the lecture's re-serialized blend.
name: Gooch teapot
camera: {position: [0.5, 1.6, 4.2], target: [0.1, 0.1, 0], fov: 40}
lights: [{type: directional, direction: [-1, -1.2, -0.6]}]
objects:
  - {name: teapot, mesh: meshes/teapot.obj, rotate: [0, 20, 0], material: {color: [0.75, 0.4, 0.25]}}
shading: {model: gooch}
outline: {method: hull, width: 2, color: [0.1, 0.1, 0.15]}
render: {size: [480, 360], background: [1, 1, 1], samples: 4}
