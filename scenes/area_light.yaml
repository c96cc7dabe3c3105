# yaml-language-server: $schema=../docs/scene.schema.json
# Area lights: a warm rect light low over the floor (its one emitting side faces the ball) and a
# cool disk above; each a uniform one-sided emitter whose diffuse is its exact irradiance, cut to
# the horizon of the surface. The highlights are sampled: 16 point lights on each light's area.
name: area lights
camera: {position: [0, 2.6, 5.5], target: [0, 0.2, 0], fov: 40}
lights:
  - {type: rect, position: [-1.6, 0.6, 0.4], direction: [1, -0.25, -0.2], up: [0, 1, 0], size: [1.4, 0.9],
     color: [1, 0.8, 0.55], intensity: 2.5}
  - {type: disk, position: [0.8, 2.2, -0.6], direction: [-0.3, -1, 0.25], up: [0, 0, -1], radius: 0.6,
     color: [0.6, 0.75, 1], intensity: 2}
objects:
  - {name: floor, mesh: plane, detail: 8, translate: [0, -0.5, 0], scale: 3, material: {color: [0.7, 0.7, 0.7], ks: 0.2, shininess: 24}}
  - {name: ball, mesh: sphere, translate: [0, 0.25, 0], scale: 0.75, material: {color: [0.8, 0.3, 0.2], shininess: 48}}
shading: {model: blinn-phong, area_method: sampled, area_samples: 16}
render: {size: [512, 384]}
