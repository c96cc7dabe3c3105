# error: animate_keys_unsorted.yaml:5:49: animate[0].keys[1][0]: t 0.25 comes before 0.5: keys ascend in t
time: {fps: 24, duration: 1}
objects: [{name: ball, mesh: sphere}]
animate:
  - {key: objects.ball.scale, keys: [[0.5, 1], [0.25, 2]]}
