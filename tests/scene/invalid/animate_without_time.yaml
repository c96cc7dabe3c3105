# error: animate_without_time.yaml:4:3: animate: needs the scene's time: (e.g. time: {fps: 24, duration: 2})
objects: [{name: ball, mesh: sphere}]
animate:
  - {key: objects.ball.scale, keys: [[0, 1]]}
