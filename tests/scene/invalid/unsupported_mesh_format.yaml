# error: unsupported_mesh_format.yaml:3:12: objects[0].mesh: unsupported mesh format '.fbx' (mesh files: obj, ply, stl, off, glb, gltf)
objects:
  - {mesh: data/car.fbx}
