# error: not_a_mapping.yaml:2:1: expected a mapping of scene keys (camera, lights, objects, shading, render)
- just
- a list
