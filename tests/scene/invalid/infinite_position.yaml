# error: infinite_position.yaml:2:41: objects[0].translate[1]: expected a finite number, got .inf
objects: [{mesh: sphere, translate: [0, .inf, 0]}]
