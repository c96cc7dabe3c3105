# error: fov_zero.yaml:3:15: camera.fov: expected a number > 0, got 0
objects: [{mesh: sphere}]
camera: {fov: 0}
