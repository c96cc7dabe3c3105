# error: hull_outline_low_above_high.yaml:3:35: outline.low: unknown key 'low' (hull outlines have: color, width, units)
objects: [{mesh: sphere}]
outline: {method: hull, width: 2, low: 0.5, high: 0.2}
