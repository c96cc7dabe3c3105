"""Screen space's per-tile light lists: which point and spot lights can reach some pixel of each
square tile of the frame, so that a pixel's light loop runs over those alone (lib/light_tiles.glsl
reads the texture made here).

A light of range r reaches only the points within r of it: its bounding sphere. The sphere lies
inside its axis-aligned box, and the box's projection inside the rectangle of its eight projected
corners, so a pixel outside that rectangle (widened by a pixel for rounding) sees no surface the
light reaches: it is conservative, never wrong, only loose (a pixel inside it still applies the
range test). A box reaching behind the eye (a perspective w <= 0 at some corner) gives the whole
frame. A light with no range is listed once, for every pixel.
"""

from __future__ import annotations

import numpy as np

from lighthouse.scene.lights import TABLE as LIGHT_TYPES
from lighthouse.shaders.features import LIGHT_TEXTURE_WIDTH as WIDTH

TILE_SIZE = 16  # pixels; bench/screen_space.py measured 8, 16 and 32 on the 1024-light scene
_CORNERS = np.array([[x, y, z] for x in (-1, 1) for y in (-1, 1) for z in (-1, 1)], np.float64)


def light_rects(eye_positions: np.ndarray, ranges: np.ndarray, projection: np.ndarray, size) -> np.ndarray:
    """(n, 4) int pixel rectangles [x0, y0, x1, y1) (GL's rows: y up) of spheres in eye space;
    an empty one (x0 >= x1) for a sphere outside the frame."""
    w, h = size
    n = len(eye_positions)
    corners = eye_positions[:, None, :] + ranges[:, None, None] * _CORNERS[None]  # (n, 8, 3)
    clip = corners @ projection[:3, :3].T + projection[:3, 3][None, None]
    cw = corners @ projection[3, :3] + projection[3, 3]
    rects = np.zeros((n, 4), np.int64)
    behind = (cw <= 1e-9).any(axis=1)
    ok = ~behind
    if ok.any():
        ndc = clip[ok, :, :2] / cw[ok, :, None]
        px = (ndc * 0.5 + 0.5) * np.array([w, h], np.float64)
        lo = np.floor(px.min(axis=1)) - 1
        hi = np.ceil(px.max(axis=1)) + 1
        rects[ok, :2] = np.clip(lo, 0, [w, h])
        rects[ok, 2:] = np.clip(hi, 0, [w, h])
    rects[behind] = (0, 0, w, h)
    return rects


def tile_lists(
    eye_positions: np.ndarray, ranges: np.ndarray, projection: np.ndarray, size, tile: int = TILE_SIZE
) -> tuple[np.ndarray, int]:
    """The int32 texels (rows * WIDTH) of the lists for lights at ``eye_positions`` with ``ranges``
    (inf: no range), and the tiles a row. Layout: lib/light_tiles.glsl."""
    w, h = size
    tx, ty = -(-w // tile), -(-h // tile)
    unbounded = np.flatnonzero(~np.isfinite(ranges))
    ranged = np.flatnonzero(np.isfinite(ranges))
    rects = light_rects(eye_positions[ranged], ranges[ranged], projection, size)
    t0 = rects[:, :2] // tile
    t1 = np.where(rects[:, 2:] > rects[:, :2], -(-rects[:, 2:] // tile), t0)  # exclusive
    spans = np.maximum(t1 - t0, 0)
    areas = spans[:, 0] * spans[:, 1]
    total = int(areas.sum())
    owner = np.repeat(np.arange(len(ranged)), areas)
    offset = np.arange(total) - np.repeat(np.cumsum(areas) - areas, areas)
    cols = spans[owner, 0]
    tiles = (t0[owner, 1] + offset // np.maximum(cols, 1)) * tx + t0[owner, 0] + offset % np.maximum(cols, 1)
    order = np.argsort(tiles, kind="stable")
    entries = ranged[owner[order]]
    counts = np.bincount(tiles, minlength=tx * ty)
    headers_at = 1 + len(unbounded)
    first = headers_at + 2 * tx * ty + np.cumsum(counts) - counts
    out = np.concatenate(
        [[len(unbounded)], unbounded, np.stack([first, counts], axis=1).reshape(-1), entries]
    ).astype(np.int32)
    rows = max(1, -(-len(out) // WIDTH))
    padded = np.zeros(rows * WIDTH, np.int32)
    padded[: len(out)] = out
    return padded, tx


def listed_lights(lights) -> tuple[list, np.ndarray]:
    """The lights of the tiled types, each type's in turn in the table's order (the lists' numbering:
    shaders/light_defines.py), and their ranges (inf: none)."""
    tiled = [name for name, t in LIGHT_TYPES.items() if t.tiled]
    listed = [li for t in tiled for li in lights if li.type == t]
    return listed, np.array([np.inf if li.range is None else li.range for li in listed], np.float64)
