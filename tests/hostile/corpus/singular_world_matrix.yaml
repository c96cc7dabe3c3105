# expect: 2 :4:38: objects[1].scale | world matrix through its parents is beyond float32
objects:
  - {mesh: sphere, name: a, scale: 1e-12}
  - {mesh: sphere, parent: a, scale: 1e-12}
