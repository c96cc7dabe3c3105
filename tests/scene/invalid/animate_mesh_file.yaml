# error: animate_mesh_file.yaml:5:11: animate[0].key: objects[0].mesh: objects[].mesh cannot change between frames: the mesh is built once for every frame
time: {fps: 24, duration: 1}
objects: [{name: ball, mesh: sphere}]
animate:
  - {key: objects.ball.mesh, keys: [[0, sphere], [1, cube]], ease: step}
