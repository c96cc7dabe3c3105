# yaml-language-server: $schema=../docs/scene.schema.json
# Your own shading model: custom_rim.glsl defines one light's contribution (Lambert) and the
# ambient term (a rim where the surface turns away from the eye). Try
#   lighthouse render custom_rim.yaml --set uniforms.u_rim_color=[1,0.4,0.1]
name: Custom model, a rim light
camera: {fov: 40}
lights:
  - {type: point, position: [2, 2, 3]}
objects:
  - {name: ball, mesh: sphere, detail: 64, material: {color: [0.8, 0.3, 0.2], ka: 0.05, kd: 0.9}}
  - {name: teapot, mesh: meshes/teapot.obj, translate: [2.2, -0.4, 0], scale: 0.8,
     uniforms: {u_rim_color: [1.0, 0.8, 0.3]}}
shading: {model: custom, glsl: custom_rim.glsl, precision: fragment, space: world}
uniforms: {u_rim_power: 2.5}
render: {size: [512, 512]}
