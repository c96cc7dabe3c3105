# error: bad_light_type.yaml:4:12: lights[0].type: 'spto' is not one of point, directional, spot, rect, disk (did you mean 'spot'?)
objects: [{mesh: sphere}]
lights:
  - {type: spto, position: [0, 1, 0]}
