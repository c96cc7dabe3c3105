# error: custom_without_glsl.yaml:3:18: shading.model: custom shading needs shading.glsl: the GLSL file defining custom_direct and custom_ambient
objects: [{mesh: sphere}]
shading: {model: custom}
