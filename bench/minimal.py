"""The smallest hand-written ModernGL program that draws the bench's reference sphere: the baseline
lighthouse's cold start and frame time are measured against (same sphere, same shading, same
512x512 RGBA32F target, same readback and sRGB PNG encoding).

    python bench/minimal.py OUT.png            # one frame, written as PNG (cold start)
    python bench/minimal.py --frames N          # N frames in process, prints the median frame time
"""

import sys
import time

import moderngl
import numpy as np
from PIL import Image

VS = """#version 330 core
in vec3 a_position; in vec3 a_normal;
uniform mat4 u_mvp;
out vec3 v_position; out vec3 v_normal;
void main() { gl_Position = u_mvp * vec4(a_position, 1.0); v_position = a_position; v_normal = a_normal; }
"""
FS = """#version 330 core
in vec3 v_position; in vec3 v_normal;
uniform vec3 u_light; uniform vec3 u_eye;
out vec4 f_color;
void main() {
    vec3 N = normalize(v_normal);
    vec3 L = normalize(u_light - v_position);
    vec3 V = normalize(u_eye - v_position);
    vec3 albedo = vec3(0.8, 0.3, 0.2);
    float NL = dot(N, L);
    vec3 c = 0.1 * albedo;
    if (NL > 0.0) c += 0.7 * albedo * NL + 0.5 * pow(max(dot(N, normalize(L + V)), 0.0), 128.0);
    f_color = vec4(c, 1.0);
}
"""


def sphere(stacks=64):
    seg = 2 * stacks
    t = np.linspace(0, np.pi, stacks + 1)[:, None]
    p = np.linspace(0, 2 * np.pi, seg + 1)[None, :]
    v = np.stack(np.broadcast_arrays(np.sin(t) * np.sin(p), np.cos(t), np.sin(t) * np.cos(p)), -1).reshape(
        -1, 3
    )
    i, j = np.meshgrid(np.arange(stacks), np.arange(seg), indexing="ij")
    a = (i * (seg + 1) + j).ravel()
    f = np.concatenate([np.stack([a, a + seg + 1, a + 1], 1), np.stack([a + 1, a + seg + 1, a + seg + 2], 1)])
    return v.astype("f4"), f.astype("u4")


def perspective_look(fov, aspect, near, far, eye):
    f = 1 / np.tan(np.radians(fov) / 2)
    proj = np.array(
        [
            [f / aspect, 0, 0, 0],
            [0, f, 0, 0],
            [0, 0, (far + near) / (near - far), 2 * far * near / (near - far)],
            [0, 0, -1, 0],
        ]
    )
    view = np.eye(4)
    view[2, 3] = -eye[2]
    return proj @ view


def setup():
    ctx = moderngl.create_standalone_context(backend="egl")
    v, f = sphere()
    prog = ctx.program(vertex_shader=VS, fragment_shader=FS)
    prog["u_mvp"].write((perspective_look(45, 1, 0.1, 100, (0, 0, 3.5))).T.astype("f4").tobytes())
    prog["u_light"].value = (2, 2, 3)
    prog["u_eye"].value = (0, 0, 3.5)
    vbo = ctx.buffer(v.tobytes())
    ibo = ctx.buffer(f.tobytes())
    vao = ctx.vertex_array(prog, [(vbo, "3f", "a_position"), (vbo, "3f", "a_normal")], index_buffer=ibo)
    fbo = ctx.framebuffer([ctx.renderbuffer((512, 512), 4, dtype="f4")], ctx.depth_renderbuffer((512, 512)))
    return ctx, vao, fbo


def frame(ctx, vao, fbo):
    fbo.use()
    fbo.clear(0, 0, 0, 1)
    ctx.enable(moderngl.DEPTH_TEST | moderngl.CULL_FACE)
    vao.render()
    return np.frombuffer(fbo.read(components=4, dtype="f4"), "f4").reshape(512, 512, 4)[::-1]


def main():
    ctx, vao, fbo = setup()
    if sys.argv[1] == "--frames":
        n = int(sys.argv[2])
        for _ in range(3):
            frame(ctx, vao, fbo)
        times = []
        for _ in range(n):
            t = time.perf_counter()
            frame(ctx, vao, fbo)
            times.append(time.perf_counter() - t)
        print(np.median(times))
        return
    img = frame(ctx, vao, fbo)
    x = np.clip(img[..., :3], 0, 1)
    srgb = np.where(x <= 0.0031308, 12.92 * x, 1.055 * x ** (1 / 2.4) - 0.055)
    Image.fromarray(np.round(srgb * 255).astype("u1")).save(sys.argv[1])


if __name__ == "__main__":
    main()
