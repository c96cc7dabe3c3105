# error: animate_value_invalid.yaml:6:26: objects[0].material.ks: expected a number >= 0, got -0.5
time: {fps: 24, duration: 1}
objects: [{name: ball, mesh: sphere}]
animate:
  - key: objects.ball.material.ks
    keys: [[0, 0.5], [1, -0.5]]
