# error: crease_angle_too_wide.yaml:3:40: objects[0].crease_angle: expected a number <= 180, got 200
objects:
  - {mesh: data/tri.stl, crease_angle: 200}
