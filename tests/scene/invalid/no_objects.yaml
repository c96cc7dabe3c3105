# error: no_objects.yaml:2:1: missing required key 'objects'
camera: {fov: 30}
