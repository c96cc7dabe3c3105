"""The GLSL guards of lib/common.glsl, evaluated on the GPU: their results are defined where GLSL's
own normalize/pow/smoothstep are undefined (zero vectors, 0^0, equal edges)."""

from __future__ import annotations

import numpy as np

from lighthouse.shaders.assemble import builtin_glsl_dir

VS = "#version 330 core\nvoid main() { gl_Position = vec4(vec2(gl_VertexID & 1, gl_VertexID >> 1) * 4.0 - 1.0, 0, 1); }"
FS = """#version 330 core
{common}
out vec4 f;
void main() {{
    int i = int(gl_FragCoord.x);
    vec3 n = safe_normalize(vec3(0.0));
    if (i == 0) f = vec4(n, length(safe_normalize(vec3(3.0, 4.0, 0.0))));
    if (i == 1) f = vec4(safe_pow(0.0, 0.0), safe_pow(0.0, 2.0), safe_pow(-1.0, 3.0), safe_pow(0.5, 2.0));
    if (i == 2) f = vec4(safe_smoothstep(0.5, 0.5, 0.49), safe_smoothstep(0.5, 0.5, 0.51),
                         safe_smoothstep(0.0, 1.0, 0.5), safe_pow(2.0, 1.0));
}}
"""


def test_guards_give_defined_values(session):
    ctx = session.frame.ctx
    common = (builtin_glsl_dir() / "lib" / "common.glsl").read_text()
    session.frame.gpu.use()
    prog = ctx.program(vertex_shader=VS, fragment_shader=FS.format(common=common))
    color = ctx.renderbuffer((3, 1), 4, dtype="f4")
    fbo = ctx.framebuffer([color])
    vao = ctx.vertex_array(prog, [])
    try:
        fbo.use()
        ctx.viewport = (0, 0, 3, 1)
        vao.render(vertices=3)
        out = np.frombuffer(fbo.read(components=4, dtype="f4"), np.float32).reshape(3, 4)
    finally:
        for obj in (vao, fbo, color, prog):
            obj.release()
    np.testing.assert_array_equal(out[0], [0, 0, 0, 1])  # zero vector -> 0, not NaN
    np.testing.assert_allclose(out[1], [1, 0, 0, 0.25], atol=1e-6)  # 0^0 = 1, clamps to [0, 1]
    np.testing.assert_allclose(out[2], [0, 1, 0.5, 1], atol=1e-6)  # equal edges: a hard step
