# expect: 2 :2:27: camera.position[2] | beyond float32's finite range
camera: {position: [0, 0, 1e308]}
objects: [{mesh: sphere}]
