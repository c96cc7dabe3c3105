# error: unknown_parent.yaml:4:26: objects[1].parent: no object is named 'rigg' (did you mean 'rig'?)
objects:
  - {name: rig, mesh: null}
  - {name: ball, parent: rigg}
