# error: detail_too_fine.yaml:3:31: objects[0].detail: detail 12 is too fine for icosphere (at most 8: subdivisions of an icosahedron, 20 * 4^d triangles)
objects:
  - {mesh: icosphere, detail: 12}
