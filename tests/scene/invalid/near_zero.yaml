# error: near_zero.yaml:3:16: camera.near: expected a number > 0, got 0
objects: [{mesh: sphere}]
camera: {near: 0}
