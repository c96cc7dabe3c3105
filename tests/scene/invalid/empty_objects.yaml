# error: empty_objects.yaml:2:10: objects: expected a list of length >= 1, got []
objects: []
