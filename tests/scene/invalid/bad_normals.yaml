# error: bad_normals.yaml:3:35: objects[0].normals: 'smoth' is not one of auto, smooth, flat, file (did you mean 'smooth'?)
objects:
  - {mesh: data/tri.stl, normals: smoth}
