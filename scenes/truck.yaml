# yaml-language-server: $schema=../docs/scene.schema.json
# A real glTF file no one here wrote: Cesium's milk truck (Khronos glTF sample models, CC BY 4.0),
# drawn with its own parts and materials (the body's texture, the glass and trim factors, the
# wheels' texture). The framed camera would see its side; this one looks from the front right.
name: Cesium milk truck
camera: {position: [6, 2.8, 6], target: [0, 1.1, 0], fov: 35}
lights:
  - {type: directional, direction: [-0.5, -1, -0.6], intensity: 0.9}
  - {type: point, position: [6, 5, 2], intensity: 0.6}
objects:
  - {name: truck, mesh: meshes/CesiumMilkTruck.glb, material: {ks: 0.3, shininess: 24}}
shading: {model: blinn-phong}
outline: {method: none}
render: {size: [400, 300], background: [0.92, 0.94, 0.97], samples: 4}
