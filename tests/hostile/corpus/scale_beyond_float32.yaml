# expect: 2 :2:33: objects[0].scale | beyond float32's finite range
objects: [{mesh: sphere, scale: 1e308}]
