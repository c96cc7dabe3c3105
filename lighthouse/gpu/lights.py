"""The light texture: every light's parameters as RGBA32F texels, read by glsl/lib/lights_pars.glsl
with texelFetch (also in the vertex shader: vertex texture fetch is core in GL 3.3).

A texture rather than uniform arrays (more than 1815 point lights overflowed the default uniform
block on llvmpipe) or a std140 uniform block (GL_MAX_UNIFORM_BLOCK_SIZE, 64 KiB on llvmpipe and many
drivers: 1365 point lights of 48 bytes). Measured on llvmpipe, 512x512, point lights of range 0.6
(ms a frame at 1, 64, 1024, 4096 lights): uniform arrays 1.6, 53, 851, fails to link; the uniform
block 2.2, 56, 852, too large; this texture 3.0, 67, 977, 3947: 15% dearer than uniforms where
those fit, and the one that holds thousands. Texel k sits at (k % WIDTH, k // WIDTH), so the count
is bounded by GL_MAX_TEXTURE_SIZE rows of WIDTH texels (16384 rows on llvmpipe: 5.5 million point
lights), i.e. by memory.
"""

from __future__ import annotations

import numpy as np

from lighthouse.scene.lights import TABLE
from lighthouse.shaders.features import LIGHT_TEXTURE_WIDTH as WIDTH


def texels_needed(counts: dict[str, int]) -> int:
    return sum(TABLE[t].world.TEXELS * n for t, n in counts.items())


def capacity(ctx) -> int:
    """The most texels this context's light texture can hold (WIDTH x GL_MAX_TEXTURE_SIZE)."""
    return WIDTH * int(ctx.info["GL_MAX_TEXTURE_SIZE"])


def pack_lights(lights, world_to_space: np.ndarray, slots=None, counts=None) -> np.ndarray:
    """The texels, (rows * WIDTH, 4) float32, of world lights carried into a lighting space: each
    type's block in the table's order (scene/lights/), each packed by its own type. ``slots``: per
    light (in ``lights``' order), its first shadow view + 1, 0 where it casts none, put in the spare
    w of its type's shadow.slot_field (the <macro>_SLOT the GLSL defines read: shaders/light_defines.py);
    ``counts`` its views, in the w of shadow.count_field for a type whose number of views varies."""
    blocks = []
    for t, kind in TABLE.items():
        index = [k for k, li in enumerate(lights) if li.type == t]
        group = [lights[k] for k in index]
        if group:
            rec = kind.world.texels(group, world_to_space)
            if slots is not None and kind.shadow is not None:
                rec[:, kind.shadow.slot_field, 3] = [slots[k] for k in index]
                if counts is not None and kind.shadow.count_field is not None:
                    rec[:, kind.shadow.count_field, 3] = [counts[k] for k in index]
            blocks.append(rec.transpose(1, 0, 2).reshape(-1, 4))  # field-major: field f of light i at f*n + i
    flat = np.concatenate(blocks) if blocks else np.zeros((0, 4))
    rows = max(1, -(-len(flat) // WIDTH))
    out = np.zeros((rows * WIDTH, 4), np.float32)
    out[: len(flat)] = flat
    return out


def light_texture(ctx, texels: np.ndarray):
    """An RGBA32F WIDTH x rows texture of packed texels, nearest (texelFetch reads it unfiltered)."""
    tex = ctx.texture((WIDTH, len(texels) // WIDTH), 4, np.ascontiguousarray(texels).tobytes(), dtype="f4")
    tex.filter = (ctx.NEAREST, ctx.NEAREST)
    tex.repeat_x = tex.repeat_y = False
    return tex
