# error: non_finite.yaml:3:15: camera.fov: expected a finite number, got .nan
objects: [{mesh: sphere}]
camera: {fov: .nan}
