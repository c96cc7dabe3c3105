"""Area lights in the exact reference: Lambert's closed form for a polygon, clipped to the horizon,
and a brute-force quadrature over the emitter that checks it (docs/conventions.md, "Area lights").

Written from the formula, in float64, sharing nothing with glsl/lib/area_lights.glsl: the edge
angles are arccos of the unit vertex directions (the GLSL uses atan2 of the cross product), the
edges are cut all at once (the GLSL walks them in a loop), and the disk is a polygon of
REF_DISK_EDGES vertices on the circle (the GLSL's 32-gon is checked against it).
"""

from __future__ import annotations

import math

import numpy as np

# The disk's polygon here: inscribed, so its area is below the disk's by (2 pi^2 / 3) / n^2, 2.5e-5
# of it at 512, a hundredth of a step at most; tests/render/test_area_lights.py checks it against the on-axis
# closed form pi r^2 / (r^2 + h^2).
REF_DISK_EDGES = 512


def frame(direction, up) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(n, x, y): the unit emitting normal, the width axis and the height axis (x cross y = n)."""
    n = np.asarray(direction, dtype=np.float64)
    n = n / np.linalg.norm(n)
    y = np.asarray(up, dtype=np.float64)
    y = y - np.dot(y, n) * n
    y = y / np.linalg.norm(y)
    return n, np.cross(y, n), y


def polygon(light) -> np.ndarray:
    """(k, 3) world vertices of a rect (its corners) or a disk (REF_DISK_EDGES on its circle), in the
    order that runs counter-clockwise about the emitting normal."""
    _, x, y = frame(light.direction, light.up)
    c = np.asarray(light.position, dtype=np.float64)
    if light.type == "rect":
        hx, hy = 0.5 * light.size[0], 0.5 * light.size[1]
        signs = [(-1, -1), (1, -1), (1, 1), (-1, 1)]
        return np.array([c + sx * hx * x + sy * hy * y for sx, sy in signs])
    t = 2.0 * math.pi * np.arange(REF_DISK_EDGES) / REF_DISK_EDGES
    return c + light.radius * (np.cos(t)[:, None] * x + np.sin(t)[:, None] * y)


def _edges(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """theta g for edges from a to b (..., 3): the angle between them (arccos of the unit vectors'
    dot) along the unit normal of their plane, b x a (it points at a counter-clockwise polygon's
    light, seen from its front)."""
    ua = a / np.maximum(np.linalg.norm(a, axis=-1, keepdims=True), 1e-300)
    ub = b / np.maximum(np.linalg.norm(b, axis=-1, keepdims=True), 1e-300)
    theta = np.arccos(np.clip(np.sum(ua * ub, axis=-1, keepdims=True), -1.0, 1.0))
    g = np.cross(ub, ua)
    norm = np.linalg.norm(g, axis=-1, keepdims=True)
    return theta * np.divide(g, norm, out=np.zeros_like(g), where=norm > 1e-300)


def _clipped_sum(v: np.ndarray, h: np.ndarray) -> np.ndarray:
    """sum of theta g over the edges of each polygon v (m, k, 3) cut to h >= 0 (m, k), with
    Sutherland-Hodgman's rule per edge: an edge inside is kept, one that leaves or enters is cut
    where h = 0, and the cut polygon is closed along the horizon from where it left to where it
    re-entered (a convex polygon does each at most once)."""
    w, hw = np.roll(v, -1, axis=1), np.roll(h, -1, axis=1)
    ina, inb = h >= 0, hw >= 0
    t = np.divide(h, h - hw, out=np.zeros_like(h), where=ina != inb)[..., None]
    cut = v + (w - v) * t
    start = np.where((ina | ~inb)[..., None], v, cut)  # an entering edge starts at the cut
    end = np.where((inb | ~ina)[..., None], w, cut)  # a leaving edge ends at it
    kept = (ina | inb)[..., None]
    total = np.sum(np.where(kept, _edges(start, end), 0.0), axis=1)
    leaves, enters = ina & ~inb, ~ina & inb
    crossed = leaves.any(axis=1)
    left = np.sum(np.where(leaves[..., None], cut, 0.0), axis=1)
    entered = np.sum(np.where(enters[..., None], cut, 0.0), axis=1)
    closing = _edges(left, entered)
    return total + np.where(crossed[:, None], closing, 0.0)


def vector_irradiance(P: np.ndarray, N: np.ndarray | None, light, chunk: int = 128) -> np.ndarray:
    """(m, 3): the vector irradiance per unit radiance, F = 1/2 sum_i theta_i g_i (theta_i the angle
    edge i subtends, g_i the unit normal of the plane through the point and the edge, pointing so
    that F points at the light), of the light's polygon at points P (m, 3), cut to the horizon of
    the normals N (m, 3) where N is given. Zero behind the emitter (one-sided). N . F is the
    projected solid angle: the irradiance per unit radiance."""
    verts = polygon(light)
    n = frame(light.direction, light.up)[0]
    P = np.asarray(P, dtype=np.float64)
    out = np.zeros((len(P), 3))
    step = max(1, chunk * 2048 // (len(verts) * 16))
    for i in range(0, len(P), step):
        p = P[i : i + step]
        v = verts[None] - p[:, None]
        h = np.ones(v.shape[:2]) if N is None else np.einsum("mkj,mj->mk", v, N[i : i + step])
        out[i : i + step] = 0.5 * _clipped_sum(v, h)
    front = (P - np.asarray(light.position, dtype=np.float64)) @ n > 0.0
    return np.where(front[:, None], out, 0.0)


def quadrature(P: np.ndarray, N: np.ndarray, light, n: int = 64) -> np.ndarray:
    """(m,) the irradiance per unit radiance by brute force: an n x n stratified grid of cells over
    the emitter (cell centres; a disk: polar cells of equal area), each its area times cos at the
    light times cos at the surface (clamped at 0) over d^2. Converges as 1/n^2 to N . F."""
    nrm, x, y = frame(light.direction, light.up)
    c = np.asarray(light.position, dtype=np.float64)
    s = (np.arange(n) + 0.5) / n
    a, b = np.meshgrid(s, s)
    if light.type == "rect":
        w, h = light.size
        q = c + ((a - 0.5) * w)[..., None] * x + ((b - 0.5) * h)[..., None] * y
        dA = w * h / n**2
    else:  # equal-area polar cells: radius sqrt(a), angle 2 pi b
        r, t = light.radius * np.sqrt(a), 2.0 * math.pi * b
        q = c + (r * np.cos(t))[..., None] * x + (r * np.sin(t))[..., None] * y
        dA = math.pi * light.radius**2 / n**2
    q = q.reshape(-1, 3)
    out = np.zeros(len(P))
    for j, (p, nn) in enumerate(zip(P, N, strict=True)):
        d = q - p
        d2 = np.sum(d * d, axis=1)
        cos_s = np.maximum(d @ nn, 0.0) / np.sqrt(d2)
        cos_l = np.maximum(-(d @ nrm), 0.0) / np.sqrt(d2)
        out[j] = np.sum(cos_s * cos_l / d2) * dA
    return out
