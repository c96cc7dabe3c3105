# Found by CI's draws (a fresh venv's Hypothesis): a plane's edge shadows a small icosphere but
# for a sliver thinner than a pixel (test_random_scenes.SHADOW_EDGE_TEXELS); kept as an example.
objects:
- name: o0
  mesh: icosphere
  detail: 4
  translate:
  - 0.0
  - 0.0
  - 0.0
  rotate:
  - 0.0
  - 0.0
  - 35.0
  scale: 1.0
  material:
    color:
    - 0.0
    - 0.0
    - 0.0
    ka: 0.0
    kd: 0.0
    ks: 0.0
    shininess: 0.0
- name: o1
  mesh: plane
  detail: 1
  translate:
  - 1.0
  - 0.0
  - 0.0
  rotate:
  - 0.0
  - 0.0
  - 0.0
  scale: 1.0
  material:
    color:
    - 0.0
    - 0.0
    - 0.0
    ka: 0.0
    kd: 0.0
    ks: 0.0
    shininess: 0.0
  parent: o0
- name: o2
  mesh: icosphere
  detail: 4
  translate:
  - 0.5
  - 0.125
  - -0.6812282457208417
  rotate:
  - 0.0
  - 0.0
  - 0.0
  scale: 0.333984375
  material:
    color:
    - 1.0
    - 0.0
    - 0.0
    ka: 0.0
    kd: 0.0
    ks: 0.0
    shininess: 0.0
  parent: o1
lights:
- type: point
  color:
  - 0.0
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
- type: spot
  color:
  - 1.0
  - 0.0
  - 0.0
  intensity: 1.0
  position:
  - 5.0
  - 0.0
  - 0.0
  attenuation:
  - 1.0
  - 0.0
  - 0.0
  direction:
  - -5.0
  - 0.0
  - 0.0
  outer: 27.0
  inner: 0.0
  shadow: true
shading:
  model: lambert
  precision: fragment
  space: object
  two_sided: false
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
  position:
  - 0.34265037768799217
  - 7.649912791166907
  - 1.3148678055800171
  target:
  - 0.3195665061283647
  - 0.1486469013906878
  - -0.00760631036042092
  fov: 25.0
  projection: orthographic
