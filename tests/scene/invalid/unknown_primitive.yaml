# error: unknown_primitive.yaml:3:12: objects[0].mesh: unknown mesh 'sphre': not one of sphere, icosphere, cube, plane, torus, cylinder, cone, nor a mesh file (obj, ply, stl, off, glb, gltf) (did you mean 'sphere'?)
objects:
  - {mesh: sphre}
