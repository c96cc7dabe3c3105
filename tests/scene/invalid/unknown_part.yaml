# error: unknown_part.yaml:3:45: objects[0].parts.wheels: car: 'data/tri.stl' has no part named 'wheels' (its parts: tri)
objects:
  - {name: car, mesh: data/tri.stl, parts: {wheels: {material: {color: [1, 0, 0]}}}}
