# error: inner_beyond_outer.yaml:4:25: lights[0].inner: inner (30) must not exceed outer (20)
objects: [{mesh: sphere}]
lights:
  - {type: spot, inner: 30, outer: 20}
