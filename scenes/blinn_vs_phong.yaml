# yaml-language-server: $schema=../docs/scene.schema.json
# Blinn-Phong's half vector against Phong's reflection vector: with (N.H)^(4 alpha) the two
# highlights nearly match in size; at grazing light Phong's is cut off and Blinn-Phong's stretches.
name: Blinn-Phong vs Phong
camera: {position: [0, 0, 6], target: [0, 0, 0], fov: 40}
lights:
  - {type: point, position: [0, 4, 3]}
objects:
  - {name: phong, mesh: sphere, detail: 48, translate: [-1.15, 0, 0], shading: {model: phong},
     material: {color: [0.2, 0.35, 0.8], ks: 0.8, shininess: 24}}
  - {name: blinn, mesh: sphere, detail: 48, translate: [1.15, 0, 0], shading: {model: blinn-phong},
     material: {color: [0.2, 0.35, 0.8], ks: 0.8, shininess: 24}}
render: {size: [768, 384]}
