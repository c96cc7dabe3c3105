# error: cyclic_parents.yaml:3:23: objects[0].parent: parents form a cycle: a -> c -> b -> a
objects:
  - {name: a, parent: c}
  - {name: b, parent: a}
  - {name: c, parent: b}
