# Found by CI's draws: a light on a sphere's surface with a short range, a pixel where N.V = 0.31:
# the facet's point lies e / |N.V| along the pixel's ray, not e along the normal (test_random_scenes.view_directions).
objects:
- name: o0
  mesh: icosphere
  detail: 4
  translate:
  - 0.0
  - 0.0
  - 1.0
  rotate:
  - 0.0
  - 0.0
  - 0.0
  scale: 1.0
  material:
    color:
    - 1.0
    - 0.0
    - 0.0
    ka: 0.0
    kd: 0.0
    ks: 0.0
    shininess: 0.0
  shading:
    model: cel
    ramp:
      steps: 1
    cel_method: ramp
    space: object
    two_sided: false
- name: o1
  mesh: icosphere
  detail: 4
  translate:
  - 0.0
  - 0.0
  - 1.0
  rotate:
  - 0.0
  - 0.0
  - 0.0
  scale: 0.5
  material:
    color:
    - 0.0
    - 0.0
    - 0.0
    ka: 0.0
    kd: 0.0
    ks: 0.0
    shininess: 0.0
  shading:
    model: cel
    ramp:
      steps: 1
    cel_method: ramp
    space: object
    two_sided: false
lights:
- type: point
  color:
  - 1.0
  - 0.0
  - 0.0
  intensity: 1.0
  position:
  - 0.0
  - 0.0
  - 0.0
  attenuation:
  - 1.0
  - 0.0
  - 0.0
  range: 1.0
shading:
  model: cel
  precision: fragment
render:
  size:
  - 48
  - 48
  background:
  - 0
  - 0
  - 0
  - 0
camera:
  theta: 10.0
  phi: 0.0
  fov: 25.0
  factor: 1.0
  orthographic: true
