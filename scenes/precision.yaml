# yaml-language-server: $schema=../docs/scene.schema.json
# Lighting precision on a low-poly sphere: per face, per vertex (Gouraud: the shading value is
# interpolated, and the highlight between vertices is lost) and per fragment (the normal is).
name: Lighting precision
camera: {position: [0, 0, 8], target: [0, 0, 0], fov: 30}
lights:
  - {type: point, position: [2, 3, 6]}
objects:
  - {name: face, mesh: sphere, detail: 6, translate: [-2.3, 0, 0], shading: {precision: face}, material: {color: [0.3, 0.7, 0.4], ks: 0.7, shininess: 40}}
  - {name: vertex, mesh: sphere, detail: 6, translate: [0, 0, 0], shading: {precision: vertex}, material: {color: [0.3, 0.7, 0.4], ks: 0.7, shininess: 40}}
  - {name: fragment, mesh: sphere, detail: 6, translate: [2.3, 0, 0], shading: {precision: fragment}, material: {color: [0.3, 0.7, 0.4], ks: 0.7, shininess: 40}}
shading: {model: phong}
render: {size: [960, 320]}
