"""The final image encoded to 8 bits on the GPU, for the PNG writer (issue #12).

Where the output is 8-bit and nothing needs the float image (no EXR, metrics or coverage), one
full-screen pass (glsl/post/encode.frag) clamps, sRGB-encodes and quantises it into an RGBA8
target, rows already top-down, and the frame reads back bytes: a quarter of the float readback,
and none of the CPU's encoding (nan_to_num, clip, pow, rint: 13 ms at 512x512, 317 ms at 2048x2048).
The bytes equal the CPU encoding (lighthouse/output/encode.py) within one step (tested), and are
the same for the same scene on the same backend. A non-finite pixel is discarded, and the
occlusion query around the pass says whether every pixel was written: an image holding NaN or Inf
is refused as on the CPU path.
"""

from __future__ import annotations

import numpy as np

STAGES = ("fullscreen.vert", "post/encode.frag")


class EncodePass:
    name = "encode"

    def __init__(self, res) -> None:
        self.ctx, self.programs = res.ctx, res.programs
        self._targets: dict[tuple[int, int], tuple[object, object]] = {}  # the latest size alone
        self._vaos: dict[int, object] = {}
        self._query = None

    def _target(self, size):
        if size not in self._targets:
            self.release_targets()
            tex = self.ctx.texture(size, 4, dtype="f1")
            self._targets[size] = (tex, self.ctx.framebuffer([tex]))
        return self._targets[size][1]

    def run(self, color_texture, size, encoding: str, alpha: bool) -> tuple[np.ndarray, bool]:
        """(H, W, 4 or 3) uint8 of ``color_texture`` (row 0 at the top), and whether it was finite."""
        program = self.programs.get(STAGES, {"ENCODE_SRGB": None} if encoding == "srgb" else {})
        vao = self._vaos.get(id(program))
        if vao is None:
            vao = self._vaos[id(program)] = self.ctx.vertex_array(program, [])
        program["u_color"].value = 0
        color_texture.use(0)
        fbo = self._target(tuple(size))
        fbo.use()
        fbo.clear(0.0, 0.0, 0.0, 0.0)
        self.ctx.disable(self.ctx.DEPTH_TEST | self.ctx.CULL_FACE | self.ctx.BLEND)
        if self._query is None:
            self._query = self.ctx.query(samples=True)
        with self._query:
            vao.render(vertices=3)
        w, h = size
        components = 4 if alpha else 3
        pixels = np.frombuffer(fbo.read(components=components, dtype="f1", alignment=1), np.uint8)
        return pixels.reshape(h, w, components), self._query.samples == w * h

    def drop_program(self, program) -> None:
        vao = self._vaos.pop(id(program), None)
        if vao is not None:
            vao.release()

    def release_targets(self) -> None:
        for tex, fbo in self._targets.values():
            fbo.release()
            tex.release()
        self._targets.clear()

    def release(self) -> None:
        self.release_targets()
        for vao in self._vaos.values():
            vao.release()
        self._vaos.clear()
        release_query = getattr(self._query, "release", None)
        if release_query is not None:
            release_query()
