"""Textures on the GPU: cel ramps (float, nearest) and albedo maps (sRGB, mipmapped), each made once."""

from __future__ import annotations

from collections import OrderedDict

import numpy as np

from lighthouse.scene import samplers

GL_SRGB8_ALPHA8 = 0x8C43


class TextureCache:
    def __init__(self, ctx) -> None:
        self.ctx = ctx
        self._textures: OrderedDict[tuple, tuple[object, object]] = OrderedDict()
        self.bytes = 0  # of every texture held: kept up to date, read after every frame

    def ramp(self, table: np.ndarray):
        """A RAMP_SIZE x 1 RGB32F texture of a baked ramp, read with texelFetch (no filtering)."""
        return self._float_table(("ramp", table.tobytes()), table[None], self.ctx.NEAREST)

    def ltc(self, lobe: str):
        """The linearly transformed cosines' table of ``lobe`` (shaders/ltc.py): an RGBA32F
        texture, filtered linearly between its nodes, clamped at its edges."""
        from lighthouse.shaders import ltc

        key = ("ltc", lobe)
        return self._float_table(key, None if key in self._textures else ltc.texels(lobe), self.ctx.LINEAR)

    def _float_table(self, key: tuple, rows, gl_filter):
        """A float texture of ``rows`` (h, w, components), clamped at its edges, made once under
        ``key`` (rows may be None where it is made already)."""
        if key not in self._textures:
            data = np.ascontiguousarray(rows, np.float32)
            h, w, components = data.shape
            tex = self.ctx.texture((w, h), components, data.tobytes(), dtype="f4")
            tex.filter = (gl_filter, gl_filter)
            tex.repeat_x = tex.repeat_y = False
            self._textures[key] = (None, tex)
            self.bytes += self._bytes(tex)
        self._textures.move_to_end(key)
        return self._textures[key][1]

    def albedo(self, image: np.ndarray, sampler, srgb: bool = True, wide: bool = False):
        """An sRGB8_ALPHA8 texture (so sampling returns linear values), read as ``sampler`` says
        (scene/samplers.py: a Sampler's wrap and filters, or a wrap alone, read trilinear); with
        ``srgb`` false an RGBA8 one, for data stored linear (an occlusion map); with ``wide`` an
        RGBA16 one of the same 8-bit values (k 257 / 65535 is k / 255 exactly), which llvmpipe
        filters in float where it filters 8-bit texels to an 8-bit result (a normal map's)."""
        s = sampler if isinstance(sampler, samplers.Sampler) else samplers.sampler(sampler)
        key = ("albedo", id(image), s, "srgb" if srgb else "wide" if wide else "data")
        if key not in self._textures:
            h, w = image.shape[:2]
            rows = np.ascontiguousarray(image[::-1])  # GL's first row is the bottom (v = 0)
            if wide:
                tex = self.ctx.texture((w, h), 4, (rows.astype(np.uint16) * 257).tobytes(), dtype="nu2")
            else:
                kind = {"internal_format": GL_SRGB8_ALPHA8} if srgb else {}
                tex = self.ctx.texture((w, h), 4, rows.tobytes(), **kind)
            if s.mipmapped:  # only a filter between levels reads them
                tex.build_mipmaps()
            tex.filter = (samplers.FILTERS[s.min].gl, samplers.FILTERS[s.mag].gl)
            u, v = (samplers.WRAPS[a] for a in s.wrap)  # mirror: folded by the program
            tex.repeat_x, tex.repeat_y = u.gpu_repeat, v.gpu_repeat
            # The image is kept in the entry, so its id() is not reused while the texture lives.
            self._textures[key] = (image, tex)
            self.bytes += self._bytes(tex)
        self._textures.move_to_end(key)
        return self._textures[key][1]

    @staticmethod
    def _bytes(tex) -> int:
        w, h = tex.size
        per = {"f4": 4, "nu2": 2}.get(tex.dtype, 1)
        return w * h * tex.components * per * 4 // 3  # with its mipmaps (at most a third more)

    def evict(self, budget: int, images, ramps) -> int:
        """Release the least recently used textures until ``budget`` bytes remain, never those made
        from ``images`` or ``ramps`` (the scene being drawn)."""
        keep = {("albedo", id(i)) for i in images} | {("ramp", r.tobytes()) for r in ramps}
        total, dropped = self.bytes, 0
        for key in list(self._textures):
            if total <= budget:
                break
            if key[:2] in keep or key[0] == "ltc":  # the tables: 3 at most, 32 KiB each, kept
                continue
            tex = self._textures.pop(key)[1]
            total -= self._bytes(tex)
            tex.release()
            dropped += 1
        self.bytes = total
        return dropped

    def retain(self, images, ramps, lobes=()) -> None:
        """Release every texture not made from ``images`` (albedo maps), ``ramps`` (tables) or
        ``lobes`` (the fitted tables of area_method: ltc)."""
        keep = {"albedo": {id(i) for i in images}, "ramp": {r.tobytes() for r in ramps}, "ltc": set(lobes)}
        for key in list(self._textures):
            if key[1] not in keep[key[0]]:
                tex = self._textures.pop(key)[1]
                self.bytes -= self._bytes(tex)
                tex.release()

    def release(self) -> None:
        for _, tex in self._textures.values():
            tex.release()
        self._textures.clear()
        self.bytes = 0
