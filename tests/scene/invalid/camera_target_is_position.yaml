# error: camera_target_is_position.yaml:3:39: camera.target: must differ from camera.position
objects: [{mesh: sphere}]
camera: {position: [1, 1, 1], target: [1, 1, 1]}
