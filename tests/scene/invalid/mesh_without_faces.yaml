# error: mesh_without_faces.yaml:3:12: objects[0].mesh: mesh file data/points.obj has no faces
objects:
  - {mesh: data/points.obj}
