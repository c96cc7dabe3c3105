# error: parts_on_primitive.yaml:3:20: objects[0].parts: parts name a mesh file's parts; 'sphere' is a primitive
objects:
  - {mesh: sphere, parts: {body: {material: {color: [1, 0, 0]}}}}
