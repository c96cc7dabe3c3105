# expect: 2 :2:77: lights[0].intensity | colour times intensity is beyond float32's finite range
lights: [{type: point, position: [1, 1, 1], color: [1e30, 1, 1], intensity: 1e30}]
objects: [{mesh: sphere}]
