# error: bad_object_precision.yaml:3:41: objects[0].shading.precision: 'pixel' is not one of face, vertex, fragment
objects:
  - {mesh: sphere, shading: {precision: pixel}}
