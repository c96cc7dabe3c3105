# yaml-language-server: $schema=../docs/scene.schema.json
# The lecture's world scene (scenes/world.yaml) with shadows: the point light casts them from a cube
# map (lights[].shadow, README "Shadows"), so Banzai stands on the #hypeplane instead of floating
# over it, and its head shades its body.
name: World scene with shadows
camera: {position: [0, 2.5, 7], target: [0, 0.4, 0], fov: 40}
lights:
  - {type: point, parent: light, position: [0, 0, 0], intensity: 1.2, shadow: true}
objects:
  - {name: rig, mesh: null, rotate: [0, 35, 0]}
  - {name: light, mesh: null, parent: rig, translate: [3, 3.5, 2]}
  - {name: banzai, mesh: icosphere, detail: 4, translate: [0, 0.6, 0], scale: 1, material: {color: [0.85, 0.6, 0.2], shininess: 48}}
  - {name: head, mesh: sphere, parent: banzai, translate: [0, 1.3, 0], scale: 0.45, material: {color: [0.9, 0.8, 0.7]}}
  - {name: hypeplane, mesh: plane, translate: [0, -0.4, 0], scale: 4, material: {color: [0.3, 0.45, 0.6], ks: 0.1}}
shading: {model: blinn-phong, precision: fragment, space: eye}
render: {size: [640, 480], samples: 4}
