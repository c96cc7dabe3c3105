# error: samples_too_many.yaml:3:19: render.samples: 32 exceeds this context's 4
objects: [{mesh: sphere}]
render: {samples: 32}
