# expect: 2 :2:38: objects[0].translate[0] | beyond float32's finite range
objects: [{mesh: sphere, translate: [1e308, 0, 0]}]
