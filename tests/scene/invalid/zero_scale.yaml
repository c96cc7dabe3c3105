# error: zero_scale.yaml:3:27: objects[0].scale: every scale must be > 0, got [1, 0, 1]
objects:
  - {mesh: sphere, scale: [1, 0, 1]}
