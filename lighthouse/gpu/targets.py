"""Offscreen render targets: RGBA32F colour plus depth, multisampled when asked and resolved."""

from __future__ import annotations

import numpy as np

from lighthouse.errors import RenderError


class Target:
    """A float framebuffer of ``size`` with ``samples`` MSAA samples, read back as (H, W, 4) top-down
    (a view with a negative row stride: every frame gets its own array)."""

    def __init__(self, ctx, size: tuple[int, int], samples: int = 1) -> None:
        self.ctx, self.size, self.samples = ctx, size, samples
        self._objects = []
        try:
            # samples=0, not 1, is a plain renderbuffer: 1 would make a multisampled one that can't be read.
            self.fbo = self._framebuffer(samples if samples > 1 else 0)
            self.resolved = self._framebuffer(0) if samples > 1 else self.fbo
        except Exception as exc:
            self.release()
            raise RenderError(
                f"cannot make a {size[0]}x{size[1]} float framebuffer with {samples} samples: {exc}"
            ) from None

    def _framebuffer(self, samples: int):
        color = self.ctx.renderbuffer(self.size, 4, samples=samples, dtype="f4")
        depth = self.ctx.depth_renderbuffer(self.size, samples=samples)
        fbo = self.ctx.framebuffer(color_attachments=[color], depth_attachment=depth)
        self._objects += [fbo, color, depth]
        return fbo

    def read(self) -> np.ndarray:
        if self.resolved is not self.fbo:
            self.ctx.copy_framebuffer(self.resolved, self.fbo)
        w, h = self.size
        image = np.empty((h, w, 4), dtype=np.float32)
        self.resolved.read_into(image, components=4, dtype="f4")
        # GL's rows run bottom-up: a flipped view, not a copy (a 4 MB copy is a tenth of a frame).
        return image[::-1]

    def release(self) -> None:
        for obj in self._objects:
            obj.release()
        self._objects = []


class TargetPool:
    """Targets kept by (size, samples) so a batch of same-sized scenes allocates once."""

    def __init__(self, ctx) -> None:
        self.ctx = ctx
        self._targets: dict[tuple, Target] = {}

    def get(self, size: tuple[int, int], samples: int) -> Target:
        key = (tuple(size), samples)
        if key not in self._targets:
            self._targets[key] = Target(self.ctx, tuple(size), samples)
        return self._targets[key]

    def release(self) -> None:
        for t in self._targets.values():
            t.release()
        self._targets.clear()
