# error: wrong_type.yaml:4:27: objects[0].material.shininess: expected a number, got 'high'
objects:
  - mesh: sphere
    material: {shininess: high}
