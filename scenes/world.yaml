# yaml-language-server: $schema=../docs/scene.schema.json
# The lecture's world scene: the eye, Banzai, the light and the #hypeplane, each relative to the
# world; the light rides on a rig, so its world position is M_rig * M_light (forward kinematics).
# The rig turns once in 4 s (render scenes/world.yaml --frames : -o world.mp4); a still is time 0.
name: World scene
camera: {position: [0, 2.5, 7], target: [0, 0.4, 0], fov: 40}
lights:
  - {type: point, parent: light, position: [0, 0, 0], intensity: 1.2}
objects:
  - {name: rig, mesh: null, rotate: [0, 35, 0]}
  - {name: light, mesh: null, parent: rig, translate: [3, 3.5, 2]}
  - {name: banzai, mesh: icosphere, detail: 4, translate: [0, 0.6, 0], scale: 1, material: {color: [0.85, 0.6, 0.2], shininess: 48}}
  - {name: head, mesh: sphere, parent: banzai, translate: [0, 1.3, 0], scale: 0.45, material: {color: [0.9, 0.8, 0.7]}}
  - {name: hypeplane, mesh: plane, translate: [0, -0.4, 0], scale: 4, material: {color: [0.3, 0.45, 0.6], ks: 0.1}}
shading: {model: blinn-phong, precision: fragment, space: eye}
render: {size: [640, 480], samples: 4}
time: {fps: 24, duration: 4}
animate:
  - {key: objects.rig.rotate, keys: [[0, [0, 35, 0]], [4, [0, 395, 0]]]}
