# error: unreadable_mesh_file.yaml:3:12: objects[0].mesh: mesh file data/garbage.ply: its PLY header's second line is not 'format FORMAT 1.0' (FORMAT: ascii, binary_little_endian, binary_big_endian)
objects:
  - {mesh: data/garbage.ply}
