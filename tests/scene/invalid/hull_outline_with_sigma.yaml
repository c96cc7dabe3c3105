# error: hull_outline_with_sigma.yaml:3:21: outline.sigma: unknown key 'sigma' (hull outlines have: color, width, units)
objects: [{mesh: sphere}]
outline: {width: 3, sigma: 1.5}
