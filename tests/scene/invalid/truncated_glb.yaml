# error: truncated_glb.yaml:3:12: objects[0].mesh: mesh file data/truncated.glb is truncated: 200 of its 1060 bytes
objects:
  - {mesh: data/truncated.glb}
