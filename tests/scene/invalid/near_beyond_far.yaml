# error: near_beyond_far.yaml:3:25: camera.far: far (5) must be greater than near (10)
objects: [{mesh: sphere}]
camera: {near: 10, far: 5}
