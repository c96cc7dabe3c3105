# expect: 2 :3:36: objects[0].scale | a's world matrix is beyond float32 (its axes scaled by 1e-200)
objects:
  - {mesh: sphere, name: a, scale: 1e-200}
  - {mesh: sphere, parent: a, scale: 1e-200}
