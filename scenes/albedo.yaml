# yaml-language-server: $schema=../docs/scene.schema.json
# Albedo maps: a checker texture (sRGB, mipmapped) on a plane and a sphere, sampled with the
# primitives' UVs; with cel shading and a warm ramp strip the flat colours carry the look.
name: Albedo maps
camera: {position: [0, 2.2, 4.5], target: [0, 0.2, 0], fov: 40}
lights: [{type: directional, direction: [-1, -2, -1]}]
objects:
  - {name: floor, mesh: plane, scale: 2.5, translate: [0, -0.8, 0], material: {color: [1, 1, 1], ks: 0.1, albedo_map: textures/checker.png}}
  - {name: ball, mesh: sphere, detail: 48, scale: 0.8, material: {color: [1, 1, 1], albedo_map: textures/checker.png},
     shading: {model: cel, ramp: {image: ramps/warm.png}}, outline: {method: hull, width: 3}}
render: {size: [480, 360], samples: 4, background: [0.16, 0.17, 0.22]}
