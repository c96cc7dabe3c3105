# yaml-language-server: $schema=../docs/scene.schema.json
# glTF's metallic-roughness model (shading.model: physical): dielectrics on the top row, metals
# below, roughness 0.1, 0.3, 0.5, 0.7 and 1 from left to right, the layout of Khronos's
# MetalRoughSpheres. Its diffuse carries a BRDF's 1/pi, so its lights are brighter than the
# lecture's scenes need.
name: Physical (metallic and roughness)
camera: {position: [0, 0, 16], target: [0, 0, 0], fov: 23}
lights:
  - {type: point, position: [-4, 5, 8], intensity: 2}
  - {type: directional, direction: [0.5, -0.3, -1], intensity: 0.8}
objects:
  - {name: m0-r0.1, translate: [-4.4, 1.1, 0], material: {color: [0.95, 0.64, 0.54], metallic: 0, roughness: 0.1}}
  - {name: m0-r0.3, translate: [-2.2, 1.1, 0], material: {color: [0.95, 0.64, 0.54], metallic: 0, roughness: 0.3}}
  - {name: m0-r0.5, translate: [0.0, 1.1, 0], material: {color: [0.95, 0.64, 0.54], metallic: 0, roughness: 0.5}}
  - {name: m0-r0.7, translate: [2.2, 1.1, 0], material: {color: [0.95, 0.64, 0.54], metallic: 0, roughness: 0.7}}
  - {name: m0-r1.0, translate: [4.4, 1.1, 0], material: {color: [0.95, 0.64, 0.54], metallic: 0, roughness: 1.0}}
  - {name: m1-r0.1, translate: [-4.4, -1.1, 0], material: {color: [0.95, 0.64, 0.54], metallic: 1, roughness: 0.1}}
  - {name: m1-r0.3, translate: [-2.2, -1.1, 0], material: {color: [0.95, 0.64, 0.54], metallic: 1, roughness: 0.3}}
  - {name: m1-r0.5, translate: [0.0, -1.1, 0], material: {color: [0.95, 0.64, 0.54], metallic: 1, roughness: 0.5}}
  - {name: m1-r0.7, translate: [2.2, -1.1, 0], material: {color: [0.95, 0.64, 0.54], metallic: 1, roughness: 0.7}}
  - {name: m1-r1.0, translate: [4.4, -1.1, 0], material: {color: [0.95, 0.64, 0.54], metallic: 1, roughness: 1.0}}
shading: {model: physical}
render: {size: [1000, 440]}
