# error: up_parallel.yaml:3:54: camera.up: must not be parallel to the view direction
objects: [{mesh: sphere}]
camera: {position: [0, 5, 0], target: [0, 0, 0], up: [0, 1, 0]}
