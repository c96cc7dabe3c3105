"""The baseline for a batch (issue #12): the smallest one-process ModernGL loop that renders N
scenes of the bench's batch (an icosphere of subdivision 3, Blinn-Phong per fragment, one point
light, 512x512, each scene its own colour) and writes each as an sRGB PNG with Pillow's defaults.
Nothing is parsed, checked or cached: it is what a hand-written program per batch costs.

    python bench/minimal_batch.py OUT_DIR N
"""

import sys
from pathlib import Path

import moderngl
import numpy as np
import trimesh
from PIL import Image

sys.path.insert(0, str(Path(__file__).resolve().parent))
from minimal import FS, VS, perspective_look

FS_COLOURED = FS.replace("uniform vec3 u_eye;", "uniform vec3 u_eye; uniform vec3 u_albedo;").replace(
    "vec3 albedo = vec3(0.8, 0.3, 0.2);", "vec3 albedo = u_albedo;"
)


def main() -> None:
    out, n = Path(sys.argv[1]), int(sys.argv[2])
    out.mkdir(parents=True, exist_ok=True)
    ctx = moderngl.create_standalone_context(backend="egl")
    mesh = trimesh.creation.icosphere(subdivisions=3)
    v = np.asarray(mesh.vertices, "f4")
    f = np.asarray(mesh.faces, "u4")
    prog = ctx.program(vertex_shader=VS, fragment_shader=FS_COLOURED)
    prog["u_mvp"].write((perspective_look(45, 1, 0.1, 100, (0, 0, 3.5))).T.astype("f4").tobytes())
    prog["u_light"].value = (2, 2, 3)
    prog["u_eye"].value = (0, 0, 3.5)
    vbo, ibo = ctx.buffer(v.tobytes()), ctx.buffer(f.tobytes())
    vao = ctx.vertex_array(prog, [(vbo, "3f", "a_position"), (vbo, "3f", "a_normal")], index_buffer=ibo)
    fbo = ctx.framebuffer([ctx.renderbuffer((512, 512), 4, dtype="f4")], ctx.depth_renderbuffer((512, 512)))
    for i in range(n):
        prog["u_albedo"].value = (0.8, 0.2 + 0.6 * i / n, 0.2)
        fbo.use()
        fbo.clear(0, 0, 0, 1)
        ctx.enable(moderngl.DEPTH_TEST | moderngl.CULL_FACE)
        vao.render()
        img = np.frombuffer(fbo.read(components=4, dtype="f4"), "f4").reshape(512, 512, 4)[::-1]
        x = np.clip(img[..., :3], 0, 1)
        srgb = np.where(x <= 0.0031308, 12.92 * x, 1.055 * x ** (1 / 2.4) - 0.055)
        Image.fromarray(np.round(srgb * 255).astype("u1")).save(out / f"s{i:03d}.png")


if __name__ == "__main__":
    main()
