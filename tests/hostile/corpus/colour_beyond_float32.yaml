# expect: 2 :2:53: lights[0].color[0] | beyond float32's finite range
lights: [{type: point, position: [1, 1, 1], color: [1e300, 1, 1]}]
objects: [{mesh: sphere}]
