"""The Phong family's specular under an area light, in NumPy: the exact answer by brute-force
quadrature over the emitter, and NumPy evaluations of the two real-time methods (representative
point, sampled) that glsl/lib/area_specular.glsl implements, for the tests and the bench.

Exact (docs/conventions.md, "Area lights"): a point light's specular is its attenuated radiance
times ks lobe(L), so an area light's is ks L times the integral of the lobe over the light's solid
angle, on the lit side (N . w > 1e-5): sum over the cells of lobe(w) cos(light) dA / d^2.
Shares no code with the GLSL.
"""

from __future__ import annotations

import math

import numpy as np

from lighthouse.exact.area import frame

TERMINATOR_EPS = 1e-5


def _unit(v: np.ndarray) -> np.ndarray:
    return v / np.maximum(np.linalg.norm(v, axis=-1, keepdims=True), 1e-300)


def lobe(model: str, N, V, W, shininess: float, blinn_exponent: float = 4.0) -> np.ndarray:
    """The lobe (..., ) for directions W toward the light: (R.W)^a (phong) or (N.H)^(b a)
    (blinn-phong), 0 off the lit side."""
    NW = np.sum(N * W, axis=-1)
    if model == "phong":
        R = 2.0 * np.sum(N * V, axis=-1, keepdims=True) * N - V
        base, e = np.sum(R * W, axis=-1), shininess
    else:
        base, e = np.sum(N * _unit(W + V), axis=-1), blinn_exponent * shininess
    return np.where(NW > TERMINATOR_EPS, np.power(np.clip(base, 0.0, 1.0), e), 0.0)


def grid(light, n: int) -> tuple[np.ndarray, float]:
    """(n*n, 3) cell centres of an n x n stratified grid over the light and the cells' area (a
    disk's: equal-area polar cells, radius sqrt(a), angle 2 pi b)."""
    _, x, y = frame(light.direction, light.up)
    c = np.asarray(light.position, dtype=np.float64)
    a, b = (m.ravel() for m in np.meshgrid((np.arange(n) + 0.5) / n, (np.arange(n) + 0.5) / n, indexing="ij"))
    if light.type == "rect":
        w, h = light.size
        u, v = (a - 0.5) * w, (b - 0.5) * h
        area = w * h
    else:
        r = light.radius * np.sqrt(a)
        u, v = r * np.cos(2 * math.pi * b), r * np.sin(2 * math.pi * b)
        area = math.pi * light.radius**2
    return c + u[:, None] * x + v[:, None] * y, area / n**2


def sum_of_points(model, P, N, V, light, points: np.ndarray, dA: float, shininess, blinn_exponent, chunk=64):
    """(m,) sum over points q of lobe(w) cos(light) dA / d^2: the specular per unit ks L."""
    n = frame(light.direction, light.up)[0]
    out = np.zeros(len(P))
    for i in range(0, len(P), chunk):
        d = points[None] - P[i : i + chunk, None]
        d2 = np.sum(d * d, axis=-1)
        W = d / np.sqrt(d2)[..., None]
        cos_l = np.maximum(-(W @ n), 0.0)
        f = lobe(model, N[i : i + chunk, None], V[i : i + chunk, None], W, shininess, blinn_exponent)
        out[i : i + chunk] = np.sum(f * cos_l / d2, axis=1) * dA
    front = (P - np.asarray(light.position)) @ n > 0.0
    return np.where(front, out, 0.0)


def exact(model, P, N, V, light, shininess, blinn_exponent=4.0, n: int = 256) -> np.ndarray:
    """The brute-force reference: an n x n grid (256: 65536 cells)."""
    q, dA = grid(light, n)
    return sum_of_points(model, P, N, V, light, q, dA, shininess, blinn_exponent)


def sampled(model, P, N, V, light, shininess, blinn_exponent=4.0, samples: int = 16) -> np.ndarray:
    q, dA = grid(light, math.isqrt(samples))
    return sum_of_points(model, P, N, V, light, q, dA, shininess, blinn_exponent)


def solid_angle(P: np.ndarray, light, edges: int = 256) -> np.ndarray:
    """(m,) the light's solid angle at P, by Van Oosterom and Strackee over a fan of triangles from
    its centre (a disk's: ``edges`` of its circle)."""
    _, x, y = frame(light.direction, light.up)
    c = np.asarray(light.position, dtype=np.float64)
    if light.type == "rect":
        hx, hy = 0.5 * light.size[0], 0.5 * light.size[1]
        ring = np.array([c + sx * hx * x + sy * hy * y for sx, sy in ((-1, -1), (1, -1), (1, 1), (-1, 1))])
    else:
        t = 2 * math.pi * np.arange(edges) / edges
        ring = c + light.radius * (np.cos(t)[:, None] * x + np.sin(t)[:, None] * y)
    a = c[None] - P
    total = np.zeros(len(P))
    for k in range(len(ring)):
        b, d = ring[k][None] - P, ring[(k + 1) % len(ring)][None] - P
        la, lb, ld = (np.linalg.norm(v, axis=1) for v in (a, b, d))
        num = np.abs(np.sum(a * np.cross(b, d), axis=1))
        den = la * lb * ld + np.sum(a * b, 1) * ld + np.sum(a * d, 1) * lb + np.sum(b * d, 1) * la
        total += 2.0 * np.arctan2(num, den)
    return total


def representative(model, P, N, V, light, shininess, blinn_exponent=4.0) -> np.ndarray:
    """Karis's representative point (glsl/lib/area_specular.glsl's definition): the reflection ray's
    meeting with the light's plane (else its point at the centre's distance pressed onto the plane),
    clamped into the light; the lobe there times the solid angle capped at 2 pi / (e + 1)."""
    W = representative_direction(P, N, V, light)
    e = shininess if model == "phong" else 0.25 * blinn_exponent * shininess
    omega = np.minimum(solid_angle(P, light), 2.0 * math.pi / (e + 1.0))
    front = (P - np.asarray(light.position, dtype=np.float64)) @ frame(light.direction, light.up)[0] > 0.0
    return np.where(front, lobe(model, N, V, W, shininess, blinn_exponent) * omega, 0.0)


def representative_direction(P, N, V, light) -> np.ndarray:
    """(m, 3) the unit direction from each point toward its representative point on the light."""
    nrm, x, y = frame(light.direction, light.up)
    c = np.asarray(light.position, dtype=np.float64)
    R = 2.0 * np.sum(N * V, axis=1, keepdims=True) * N - V
    to_c = c[None] - P
    along = R @ nrm
    t = np.divide(to_c @ nrm, along, out=np.full(len(P), -1.0), where=along < -1e-6)
    t = np.where(t > 0, t, np.linalg.norm(to_c, axis=1))
    q = P + R * t[:, None]
    local = q - c
    if light.type == "rect":
        u = np.clip(local @ x, -0.5 * light.size[0], 0.5 * light.size[0])
        v = np.clip(local @ y, -0.5 * light.size[1], 0.5 * light.size[1])
    else:
        u, v = local @ x, local @ y
        s = np.minimum(1.0, light.radius / np.maximum(np.hypot(u, v), 1e-300))
        u, v = u * s, v * s
    return _unit(c + u[:, None] * x + v[:, None] * y - P)
