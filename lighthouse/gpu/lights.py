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

from lighthouse.shaders.features import LIGHT_TEXTURE_WIDTH as WIDTH

# Texels a light of each type takes; lights_pars.glsl's *_TEXELS, in this order in the texture.
TEXELS = {"point": 3, "directional": 2, "spot": 4}


def texels_needed(counts: dict[str, int]) -> int:
    return sum(TEXELS[t] * n for t, n in counts.items())


def capacity(ctx) -> int:
    """The most texels this context's light texture can hold (WIDTH x GL_MAX_TEXTURE_SIZE)."""
    return WIDTH * int(ctx.info["GL_MAX_TEXTURE_SIZE"])


def _rows(m: np.ndarray, v: np.ndarray, w: float) -> np.ndarray:
    """(n, 3) points (w = 1) or directions (w = 0) through the 4x4 matrix ``m``."""
    out = v @ m[:3, :3].T
    if w:
        out = out + m[:3, 3]
        out = out / (v @ m[3, :3] + m[3, 3])[:, None]
    return out


def _unit(v: np.ndarray) -> np.ndarray:
    n = np.linalg.norm(v, axis=1, keepdims=True)
    return np.divide(v, n, out=np.zeros_like(v), where=n > 0)


def _inv_range(lights) -> np.ndarray:
    return np.array([0.0 if li.range is None else 1.0 / li.range for li in lights])


def pack_lights(lights, world_to_space: np.ndarray) -> np.ndarray:
    """The texels, (rows * WIDTH, 4) float32, of world lights carried into a lighting space."""
    by_type = {t: [li for li in lights if li.type == t] for t in TEXELS}
    blocks = []
    for t, group in by_type.items():
        if not group:
            continue
        rec = np.zeros((len(group), TEXELS[t], 4))
        radiance = np.array([li.radiance for li in group], dtype=np.float64)
        if t == "directional":
            rec[:, 0, :3] = _unit(_rows(world_to_space, np.array([li.direction for li in group]), 0.0))
            rec[:, 1, :3] = radiance
        else:
            rec[:, 0, :3] = _rows(world_to_space, np.array([li.position for li in group]), 1.0)
            rec[:, 0, 3] = _inv_range(group)
            rec[:, 1, :3] = radiance
            rec[:, 2, :3] = np.array([li.attenuation for li in group], dtype=np.float64)
        if t == "spot":
            rec[:, 1, 3] = np.cos(np.radians([li.inner for li in group]))
            rec[:, 2, 3] = np.cos(np.radians([li.outer for li in group]))
            rec[:, 3, :3] = _unit(_rows(world_to_space, np.array([li.direction for li in group]), 0.0))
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
