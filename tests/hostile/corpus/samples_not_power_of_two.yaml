# expect: 2 :2:19: render.samples | 3 is not a power of two
render: {samples: 3}
objects: [{mesh: sphere}]
