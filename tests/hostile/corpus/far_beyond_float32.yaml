# expect: 2 :2:15: camera.far | beyond float32's finite range
camera: {far: 1e300}
objects: [{mesh: sphere}]
