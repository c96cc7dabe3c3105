# yaml-language-server: $schema=../docs/scene.schema.json
# Toon shading: the serialized Lambert coefficient through a 4-step ramp, a hard specular band,
# and a hull outline (the second geometry pass with front faces culled).
name: Toon sphere
camera: {position: [0, 0, 4], fov: 40}
lights: [{type: directional, direction: [-1, -1, -1]}]
objects:
  - {name: ball, mesh: sphere, detail: 48, material: {color: [0.9, 0.35, 0.2], ka: 0.15, ks: 0.6, shininess: 24}}
shading: {model: cel, ramp: {steps: 4}, cel_specular: 0.85}
outline: {method: hull, width: 4}
render: {size: [400, 400], background: [0.95, 0.93, 0.88]}
