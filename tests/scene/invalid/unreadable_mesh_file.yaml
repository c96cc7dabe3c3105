# error: unreadable_mesh_file.yaml:3:12: objects[0].mesh: mesh file data/garbage.ply is not a readable PLY file (truncated or corrupt)
objects:
  - {mesh: data/garbage.ply}
