# error: shadow_bad_filter.yaml:3:40: lights[0].shadow.filter: 'pfc' is not one of none, pcf (did you mean 'pcf'?)
objects: [{mesh: sphere}]
lights: [{type: spot, shadow: {filter: pfc}}]
