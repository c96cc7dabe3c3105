# error: shadow_even_kernel.yaml:3:60: lights[0].shadow.kernel: must be odd (centred), got 4
objects: [{mesh: sphere}]
lights: [{type: directional, shadow: {filter: pcf, kernel: 4}}]
