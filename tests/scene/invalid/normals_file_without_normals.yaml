# error: normals_file_without_normals.yaml:3:35: objects[0].normals: mesh file data/tri.stl has no normals of its own (normals: file); use auto, smooth or flat
objects:
  - {mesh: data/tri.stl, normals: file}
