# error: ramp_stops_descending.yaml:3:37: shading.ramp.stops: the stops' x values must ascend
objects: [{mesh: sphere}]
shading: {model: cel, ramp: {stops: [[0.5, 1], [0.2, 0.3]]}}
