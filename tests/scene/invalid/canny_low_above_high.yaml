# error: canny_low_above_high.yaml:3:31: outline.low: low (0.5) must not exceed high (0.2)
objects: [{mesh: sphere}]
outline: {method: canny, low: 0.5, high: 0.2}
