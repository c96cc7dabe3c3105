# yaml-language-server: $schema=../docs/scene.schema.json
# Transparency (material.alpha_mode: blend, a glTF's alphaMode BLEND): three see-through spheres
# over a checker floor, drawn after the opaque floor, farthest first, each composited by its alpha
# (0.3, 0.5, 0.7 from left to right) over what is behind it. They overlap on screen but do not
# interpenetrate, so the order by object is the per-pixel order (docs: meshes, transparency).
name: Transparency
camera: {position: [0, 2.0, 5.0], target: [0, 0.2, 0], fov: 38}
lights:
  - {type: directional, direction: [-1, -2, -1]}
  - {type: point, position: [2, 3, 3], intensity: 0.5}
objects:
  - {name: floor, mesh: plane, scale: 2.5, translate: [0, -0.8, 0], material: {color: [1, 1, 1], ks: 0.1, albedo_map: textures/checker.png}}
  - {name: red, mesh: sphere, detail: 48, scale: 0.7, translate: [-1.0, 0, -0.6], material: {color: [0.9, 0.15, 0.1], alpha: 0.3, alpha_mode: blend}}
  - {name: green, mesh: sphere, detail: 48, scale: 0.7, translate: [0.1, 0, 0.2], material: {color: [0.1, 0.8, 0.2], alpha: 0.5, alpha_mode: blend}}
  - {name: blue, mesh: sphere, detail: 48, scale: 0.7, translate: [1.1, 0, 1.0], material: {color: [0.1, 0.3, 0.9], alpha: 0.7, alpha_mode: blend}}
shading: {model: blinn-phong}
render: {size: [480, 360], samples: 4, background: [0.16, 0.17, 0.22]}
