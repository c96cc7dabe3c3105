"""Albedo maps in the exact reference: the texture at each hit's texture coordinates, sampled from
its full-resolution image by bilinear interpolation of the sRGB-decoded texels, or the nearest
texel where the map's magnification filter is nearest (the texture's own value at the pixel's
centre; the renderer's mipmaps average a pixel's footprint instead, which is where a
high-frequency texture's two images differ), with the map's wrap on each axis.

Written from the definitions, sharing only names with the renderer: the primitives' texture
coordinates are worked out here from the analytic surface point (the renderer stores them per
vertex), a mesh's are its vertices' interpolated by the hit's barycentric weights (exact/mesh.py).
"""

from __future__ import annotations

import numpy as np


def srgb_decode(c: np.ndarray) -> np.ndarray:
    """IEC 61966-2-1's sRGB to linear, as a GL SRGB8_ALPHA8 texture decodes each texel."""
    return np.where(c <= 0.04045, c / 12.92, ((c + 0.055) / 1.055) ** 2.4)


def linear_texels(rgba8: np.ndarray) -> np.ndarray:
    """(H, W, 3) float64 linear RGB of an (H, W, 4) 8-bit sRGB image (row 0 at the top)."""
    return srgb_decode(np.asarray(rgba8, dtype=np.float64)[..., :3] / 255.0)


def alpha_texels(rgba8: np.ndarray) -> np.ndarray:
    """(H, W, 1) float64 alpha of an (H, W, 4) 8-bit image: linear as stored (sRGB is colour only)."""
    return np.asarray(rgba8, dtype=np.float64)[..., 3:] / 255.0


def primitive_uv(shape: str, p: np.ndarray) -> np.ndarray:
    """(N, 2) texture coordinates (v up) at object-space points p of a primitive's exact surface:
    the UV sphere's longitude and latitude (u = phi / 2 pi from +z toward +x, v = 1 - theta / pi
    from the +y pole), the icosphere's (u = 1/2 + atan2(x, z) / 2 pi, v = 1/2 + asin(y) / pi), the
    plane's x and z mapped from [-1, 1] (v = 1 at z = -1)."""
    x, y, z = p[:, 0], p[:, 1], p[:, 2]
    if shape == "sphere":
        r = np.linalg.norm(p, axis=1)
        phi = np.mod(np.arctan2(x, z), 2 * np.pi)
        theta = np.arccos(np.clip(y / np.where(r > 0, r, 1), -1, 1))
        return np.stack([phi / (2 * np.pi), 1 - theta / np.pi], 1)
    if shape == "icosphere":
        r = np.linalg.norm(p, axis=1)
        return np.stack(
            [0.5 + np.arctan2(x, z) / (2 * np.pi), 0.5 + np.arcsin(np.clip(y / r, -1, 1)) / np.pi], 1
        )
    if shape == "plane":
        return np.stack([(x + 1) / 2, 1 - (z + 1) / 2], 1)
    raise ValueError(f"no texture coordinates for {shape!r}")


def _texel_index(i: np.ndarray, size: int, wrap: str) -> np.ndarray:
    """Texel i's index in an image of ``size`` texels along one axis, as OpenGL 4.6 (8.14.2) has
    it: repeat takes i mod size; clamp to edge the nearest of 0 and size - 1; mirrored repeat
    (size - 1) - mirror((i mod 2 size) - size), where mirror(a) = a for a >= 0, else -(1 + a)."""
    if wrap == "repeat":
        return np.mod(i, size)
    if wrap == "clamp":
        return np.clip(i, 0, size - 1)
    a = np.mod(i, 2 * size) - size
    return (size - 1) - np.where(a >= 0, a, -(1 + a))


def sample(texels: np.ndarray, uv: np.ndarray, sampler) -> np.ndarray:
    """(N, C) samples of ``texels`` (H, W, C) at uv (N, 2), v up, texel centres at (i + 1/2) / size,
    by ``sampler`` (scene/samplers.py: a Sampler, or a wrap alone: one name or a (u's, v's) pair)
    on each axis: repeat (the neighbours across an edge are the opposite edge's), clamp (the edge
    texel continues) or mirror (every other copy mirrored, the edge texel its own neighbour). The
    magnification filter decides the texels' weights, the image being read at full resolution:
    bilinear (linear), or the texel the point falls in (nearest: floor(u size))."""
    h, w = texels.shape[:2]
    # A sampler as the scene resolved it (its fields read by name: nothing of it is imported).
    wrap = getattr(sampler, "wrap", sampler)
    wrap_u, wrap_v = (wrap, wrap) if isinstance(wrap, str) else wrap
    nearest = getattr(sampler, "mag", "linear") == "nearest"

    def at(ix, iy):
        ix, iy = _texel_index(ix, w, wrap_u), _texel_index(iy, h, wrap_v)
        return texels[iy.astype(np.int64), ix.astype(np.int64)]

    if nearest:
        return at(np.floor(uv[:, 0] * w), np.floor((1.0 - uv[:, 1]) * h))
    x = uv[:, 0] * w - 0.5
    y = (1.0 - uv[:, 1]) * h - 0.5
    x0, y0 = np.floor(x), np.floor(y)
    fx, fy = (x - x0)[:, None], (y - y0)[:, None]
    top = at(x0, y0) * (1 - fx) + at(x0 + 1, y0) * fx
    bottom = at(x0, y0 + 1) * (1 - fx) + at(x0 + 1, y0 + 1) * fx
    return top * (1 - fy) + bottom * fy
