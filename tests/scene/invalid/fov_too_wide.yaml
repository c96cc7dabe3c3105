# error: fov_too_wide.yaml:3:15: camera.fov: expected a number < 180, got 180
objects: [{mesh: sphere}]
camera: {fov: 180}
