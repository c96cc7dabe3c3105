# error: yaml_syntax.yaml:3:1: invalid YAML: expected ',' or ']', but got '<scalar>'
objects: [{mesh: sphere}
lights: []
