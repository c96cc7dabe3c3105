# error: shadow_too_many_views.yaml:3:147: lights[4].shadow: more than 24 shadow-map views (views a light takes: point 6, directional 1 a cascade, spot 1): cast fewer shadows
objects: [{mesh: sphere}]
lights: [{type: point, shadow: true}, {type: point, shadow: true}, {type: point, shadow: true}, {type: point, shadow: true}, {type: spot, shadow: true}]
