# expect: 2 :2:16: render.size | GiB of framebuffers and images (132 bytes a pixel), over the limit of 4 GiB
render: {size: [16384, 16384], samples: 4}
objects: [{mesh: sphere}]
