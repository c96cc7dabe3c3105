# expect: 2 :2:15: camera.fov | is too narrow for float32
camera: {fov: 1e-300}
objects: [{mesh: sphere}]
