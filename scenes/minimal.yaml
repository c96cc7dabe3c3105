# yaml-language-server: $schema=../docs/scene.schema.json
# The smallest scene: every other key has a default (a framed camera, one white point light).
objects: [{mesh: sphere}]
