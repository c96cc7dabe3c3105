# error: gltf_without_bin.yaml:3:12: objects[0].mesh: mesh file data/no_bin.gltf: the buffer 'TestScene.bin' it names is missing
objects:
  - {mesh: data/no_bin.gltf}
