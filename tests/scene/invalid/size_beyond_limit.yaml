# error: size_beyond_limit.yaml:4:9: render.size: 100000x64 exceeds this context's limit of 16384
objects: [{mesh: sphere}]
render:
  size: [100000, 64]
