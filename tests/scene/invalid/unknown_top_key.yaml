# error: unknown_top_key.yaml:3:1: camra: unknown key 'camra' (did you mean 'camera'?)
objects: [{mesh: sphere}]
camra: {fov: 30}
