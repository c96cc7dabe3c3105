# error: unreadable_mesh_file.yaml:3:12: objects[0].mesh: cannot read mesh file data/garbage.ply: list index out of range
objects:
  - {mesh: data/garbage.ply}
