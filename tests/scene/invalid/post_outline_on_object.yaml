# error: post_outline_on_object.yaml:3:38: objects[0].outline.method: sobel is a post-process of the whole frame: set it in the scene's outline
objects:
  - {mesh: sphere, outline: {method: sobel}}
