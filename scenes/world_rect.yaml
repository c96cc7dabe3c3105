# yaml-language-server: $schema=../docs/scene.schema.json
# The lecture's world scene with its point light swapped for a rect light (2 x 1.2, facing Banzai):
# the diffuse is the rectangle's exact irradiance, the highlights Karis's representative point.
name: World scene, rect light
camera: {position: [0, 2.5, 7], target: [0, 0.4, 0], fov: 40}
lights:
  - {type: rect, parent: light, position: [0, 0, 0], direction: [-3, -3.9, -2], up: [0, 1, 0], size: [2, 1.2],
     intensity: 9}
objects:
  - {name: rig, mesh: null, rotate: [0, 35, 0]}
  - {name: light, mesh: null, parent: rig, translate: [3, 3.5, 2]}
  - {name: banzai, mesh: icosphere, detail: 4, translate: [0, 0.6, 0], scale: 1, material: {color: [0.85, 0.6, 0.2], shininess: 48}}
  - {name: head, mesh: sphere, parent: banzai, translate: [0, 1.3, 0], scale: 0.45, material: {color: [0.9, 0.8, 0.7]}}
  - {name: hypeplane, mesh: plane, translate: [0, -0.4, 0], scale: 4, material: {color: [0.3, 0.45, 0.6], ks: 0.1}}
shading: {model: blinn-phong, precision: fragment, space: eye, area_method: representative}
render: {size: [640, 480], samples: 4}
