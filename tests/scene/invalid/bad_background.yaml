# error: bad_background.yaml:3:22: render.background: expected a list of length >= 3, got [0, 0]
objects: [{mesh: sphere}]
render: {background: [0, 0]}
