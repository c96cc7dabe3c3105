"""Offscreen render targets: RGBA32F colour plus depth, multisampled when asked and resolved, or
with textures and a geometry buffer when a post-process reads them."""

from __future__ import annotations

from collections import OrderedDict

import numpy as np

from lighthouse.errors import RenderError


class Target:
    """A float framebuffer of ``size``, read back as (H, W, 4) top-down (a view with a negative row
    stride: every frame gets its own array).

    samples > 1: multisampled renderbuffers, resolved into a plain one before reading.
    layout (a scene/gbuffer_layouts.Layout): colour and geometry buffer as textures in the layout's
    formats, for post-processing and screen-space lighting; ``color_only`` draws to the colour
    alone, for passes that do not write the geometry buffer. deferred: also the (albedo, object)
    attachment, with ``geometry`` (the geometry pass's framebuffer) and ``lighting`` (colour, no
    depth: the lighting pass samples the depth buffer of the depth-buffer layouts).
    """

    def __init__(
        self, ctx, size: tuple[int, int], samples: int = 1, layout=None, deferred: bool = False
    ) -> None:
        self.ctx, self.size, self.samples = ctx, size, samples
        self._objects: list = []
        self.color_texture = self.gbuffer_texture = self.albedo_texture = self.depth_texture = None
        try:
            if layout is not None:
                self._textured(layout, deferred)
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
        if samples:
            color = self._keep(self.ctx.renderbuffer(self.size, 4, samples=samples, dtype="f4"))
        else:  # single-sample: a texture, which the 8-bit encoding pass samples (frame/encode.py)
            color = self.color_texture = self._texture(4, "f4")
        depth = self._keep(self.ctx.depth_renderbuffer(self.size, samples=samples))
        return self._keep(self.ctx.framebuffer(color_attachments=[color], depth_attachment=depth))

    def _texture(self, components: int, dtype: str):
        tex = self._keep(self.ctx.texture(self.size, components, dtype=dtype))
        tex.filter = (self.ctx.NEAREST, self.ctx.NEAREST)
        tex.repeat_x = tex.repeat_y = False
        return tex

    def _textured(self, layout, deferred: bool) -> None:
        self.color_texture = self._texture(4, "f4")
        self.gbuffer_texture = self._texture(*layout.normal)
        if layout.depth_buffer:
            depth = self.depth_texture = self._keep(self.ctx.depth_texture(self.size))
            depth.filter = (self.ctx.NEAREST, self.ctx.NEAREST)
            depth.repeat_x = depth.repeat_y = False
        else:
            depth = self._keep(self.ctx.depth_renderbuffer(self.size))
        fb = self.ctx.framebuffer
        self.fbo = self._keep(fb([self.color_texture, self.gbuffer_texture], depth))
        self.color_only = self._keep(fb([self.color_texture], depth))
        self.gbuffer_only = self._keep(fb([self.gbuffer_texture]))
        self.albedo_only = None
        if deferred:
            self.albedo_texture = self._texture(4, layout.albedo_dtype)
            self.geometry = self._keep(fb([self.gbuffer_texture, self.albedo_texture], depth))
            self.lighting = self._keep(fb([self.color_texture]))
            self.albedo_only = self._keep(fb([self.albedo_texture]))
        self.resolved = self.fbo

    def clear(self, background: tuple[float, float, float, float], far: float) -> None:
        if self.gbuffer_texture is not None:
            # Background in the geometry buffer: no normal, and a depth beyond everything drawn
            # (a framebuffer of its own, since a clear sets every attachment to one value); no
            # object's index (-1) where screen space reads whose material a pixel has.
            self.gbuffer_only.clear(0.0, 0.0, 0.0, far)
            if self.albedo_only is not None:
                self.albedo_only.clear(0.0, 0.0, 0.0, -1.0)
        # Last: moderngl's clear() sets the GL write masks to the cleared framebuffer's and leaves
        # them so. After the geometry buffer's (no depth attachment: depth mask off) the forward
        # pass wrote no depth, so a frame with a post-process outline had no occlusion (issue #9).
        # The colour alone (and depth): a clear of ``fbo`` would set the geometry buffer to the
        # background colour too, as it did until screen space's depth-buffer layouts showed it.
        self.color_only.clear(*background, depth=1.0)

    def resolve(self) -> None:
        """A multisampled frame resolved into ``resolved`` (and its ``color_texture``)."""
        if self.resolved is not self.fbo:
            self.ctx.copy_framebuffer(self.resolved, self.fbo)

    def read(self) -> np.ndarray:
        self.resolve()
        w, h = self.size
        image = np.empty((h, w, 4), dtype=np.float32)
        self.resolved.read_into(image, components=4, dtype="f4", attachment=0)
        # GL's rows run bottom-up: a flipped view, not a copy (a 4 MB copy is a tenth of a frame).
        return image[::-1]

    @property
    def bytes(self) -> int:
        """What its attachments hold (moderngl's objects report no size: from their formats)."""
        total = 0
        for obj in self._objects:
            size, components = getattr(obj, "size", None), getattr(obj, "components", None)
            if size is None or components is None:
                continue  # a framebuffer: its attachments are counted
            per = {"f4": 4, "f2": 2, "f1": 1, "nu2": 2}.get(getattr(obj, "dtype", "f4"), 4)
            total += size[0] * size[1] * max(getattr(obj, "samples", 0), 1) * components * per
        return total

    def release(self) -> None:
        for obj in reversed(self._objects):
            obj.release()
        self._objects = []


class TargetPool:
    """Targets kept by (size, samples, layout, deferred) so a batch of same-sized scenes allocates
    once; past ``budget`` bytes the least recently used are released (the one just asked for stays)."""

    def __init__(self, ctx, budget: int | None = None) -> None:
        from lighthouse import limits

        self.ctx = ctx
        self.budget = limits.TARGET_POOL_BYTES if budget is None else budget
        self._targets: OrderedDict[tuple, Target] = OrderedDict()

    def get(self, size: tuple[int, int], samples: int, layout=None, deferred: bool = False) -> Target:
        key = (tuple(size), samples, layout, deferred)
        if key not in self._targets:
            self._targets[key] = Target(self.ctx, tuple(size), samples, layout, deferred)
        self._targets.move_to_end(key)
        while len(self._targets) > 1 and self.bytes > self.budget:
            self._targets.popitem(last=False)[1].release()
        return self._targets[key]

    @property
    def bytes(self) -> int:
        return sum(t.bytes for t in self._targets.values())

    def __len__(self) -> int:
        return len(self._targets)

    def release(self) -> None:
        for t in self._targets.values():
            t.release()
        self._targets.clear()
