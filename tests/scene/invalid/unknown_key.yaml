# error: unknown_key.yaml:4:16: objects[0].material.colour: unknown key 'colour' (did you mean 'color'?)
objects:
  - mesh: sphere
    material: {colour: [1, 0, 0]}
