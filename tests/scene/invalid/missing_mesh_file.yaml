# error: missing_mesh_file.yaml:3:12: objects[0].mesh: mesh file not found: data/nowhere.obj
objects:
  - {mesh: data/nowhere.obj}
