# expect: 2 :2:16: render.size | GiB of framebuffers, over the limit of 4 GiB
render: {size: [16384, 16384], samples: 4}
objects: [{mesh: sphere}]
