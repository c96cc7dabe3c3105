"""Hot reload: ``lighthouse watch`` re-renders on every save of the scene, a file it references or
a shader it includes, and (with --serve) shows the result live in a browser."""
