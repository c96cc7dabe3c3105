"""Offscreen render targets: RGBA32F colour plus depth, multisampled when asked and resolved, or
with textures and a geometry buffer when a post-process reads them."""

from __future__ import annotations

import numpy as np

from lighthouse.errors import RenderError


class Target:
    """A float framebuffer of ``size``, read back as (H, W, 4) top-down (a view with a negative row
    stride: every frame gets its own array).

    samples > 1: multisampled renderbuffers, resolved into a plain one before reading.
    gbuffer: colour and geometry buffer (eye normal, eye depth) as textures, for post-processing;
    ``color_only`` draws to the colour alone, for passes that do not write the geometry buffer.
    """

    def __init__(self, ctx, size: tuple[int, int], samples: int = 1, gbuffer: bool = False) -> None:
        self.ctx, self.size, self.samples = ctx, size, samples
        self._objects: list = []
        self.color_texture = self.gbuffer_texture = None
        try:
            if gbuffer:
                self._textured()
            else:
                # samples=0, not 1: a 1-sample renderbuffer is multisampled and cannot be read.
                self.fbo = self._framebuffer(samples if samples > 1 else 0)
                self.color_only = self.fbo
                self.resolved = self._framebuffer(0) if samples > 1 else self.fbo
        except Exception as exc:  # moderngl raises its bare Error for any allocation failure
            self.release()
            raise RenderError(
                f"cannot make a {size[0]}x{size[1]} float framebuffer with {samples} samples: {exc}"
            ) from None

    def _keep(self, *objects):
        self._objects += objects
        return objects[0]

    def _framebuffer(self, samples: int):
        color = self._keep(self.ctx.renderbuffer(self.size, 4, samples=samples, dtype="f4"))
        depth = self._keep(self.ctx.depth_renderbuffer(self.size, samples=samples))
        return self._keep(self.ctx.framebuffer(color_attachments=[color], depth_attachment=depth))

    def _textured(self) -> None:
        self.color_texture = self._keep(self.ctx.texture(self.size, 4, dtype="f4"))
        self.gbuffer_texture = self._keep(self.ctx.texture(self.size, 4, dtype="f4"))
        for tex in (self.color_texture, self.gbuffer_texture):
            tex.filter = (self.ctx.NEAREST, self.ctx.NEAREST)
            tex.repeat_x = tex.repeat_y = False
        depth = self._keep(self.ctx.depth_renderbuffer(self.size))
        self.fbo = self._keep(self.ctx.framebuffer([self.color_texture, self.gbuffer_texture], depth))
        self.color_only = self._keep(self.ctx.framebuffer([self.color_texture], depth))
        self.gbuffer_only = self._keep(self.ctx.framebuffer([self.gbuffer_texture]))
        self.resolved = self.fbo

    def clear(self, background: tuple[float, float, float, float], far: float) -> None:
        if self.gbuffer_texture is not None:
            # Background in the geometry buffer: no normal, and a depth beyond everything drawn
            # (a framebuffer of its own, since a clear sets every attachment to one value).
            self.gbuffer_only.clear(0.0, 0.0, 0.0, far)
        # Last: moderngl's clear() sets the GL write masks to the cleared framebuffer's and leaves
        # them so. After the geometry buffer's (no depth attachment: depth mask off) the forward
        # pass wrote no depth, so a frame with a post-process outline had no occlusion (issue #9).
        self.fbo.clear(*background, depth=1.0)

    def read(self) -> np.ndarray:
        if self.resolved is not self.fbo:
            self.ctx.copy_framebuffer(self.resolved, self.fbo)
        w, h = self.size
        image = np.empty((h, w, 4), dtype=np.float32)
        self.resolved.read_into(image, components=4, dtype="f4", attachment=0)
        # GL's rows run bottom-up: a flipped view, not a copy (a 4 MB copy is a tenth of a frame).
        return image[::-1]

    def release(self) -> None:
        for obj in reversed(self._objects):
            obj.release()
        self._objects = []


class TargetPool:
    """Targets kept by (size, samples, gbuffer) so a batch of same-sized scenes allocates once."""

    def __init__(self, ctx) -> None:
        self.ctx = ctx
        self._targets: dict[tuple, Target] = {}

    def get(self, size: tuple[int, int], samples: int, gbuffer: bool = False) -> Target:
        key = (tuple(size), samples, gbuffer)
        if key not in self._targets:
            self._targets[key] = Target(self.ctx, tuple(size), samples, gbuffer)
        return self._targets[key]

    def release(self) -> None:
        for t in self._targets.values():
            t.release()
        self._targets.clear()
