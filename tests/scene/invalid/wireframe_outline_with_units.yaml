# error: wireframe_outline_with_units.yaml:3:47: objects[0].outline.units: unknown key 'units' (wireframe outlines have: color, width)
objects:
  - {mesh: cube, outline: {method: wireframe, units: world}}
