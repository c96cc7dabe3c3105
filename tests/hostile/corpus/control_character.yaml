# expect: 2 :3:1 | invalid YAML: control character #x0001 is not allowed
render: {size: [16, 16]}
objects: [{mesh: sphere}]
