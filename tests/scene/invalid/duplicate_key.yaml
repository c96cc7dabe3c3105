# error: duplicate_key.yaml:3:19: camera.fov: duplicate key
objects: [{mesh: sphere}]
camera: {fov: 30, fov: 40}
