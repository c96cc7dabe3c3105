# error: duplicate_names.yaml:4:12: objects[1].name: duplicate name 'ball' (also objects[0])
objects:
  - {name: ball, mesh: sphere}
  - {name: ball, mesh: cube}
