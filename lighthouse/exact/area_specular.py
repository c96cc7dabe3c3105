"""The specular under an area light, in NumPy: the exact answer by brute-force quadrature over the
emitter (the Phong family's and the physical model's), and NumPy evaluations of the real-time
methods (representative point, sampled, linearly transformed cosines) that
glsl/lib/area_specular.glsl implements, for the tests and the bench.

Exact (docs/conventions.md, "Area lights"): a point light's specular is its attenuated radiance
times ks lobe(L), so an area light's is ks L times the integral of the lobe over the light's solid
angle, on the lit side (N . w > 1e-5): sum over the cells of lobe(w) cos(light) dA / d^2.
Shares no code with the GLSL.
"""

from __future__ import annotations

import functools
import math
from pathlib import Path

import numpy as np

from lighthouse.exact.area import _clipped_sum, frame, polygon
from lighthouse.exact.physical import ALPHA_MIN, smith_g

# The fitted tables (scripts/ltc/fit.py), read here from the file itself: the data is shared with
# the renderer, the lookup and the integral are not.
LTC_PATH = Path(__file__).resolve().parents[1] / "data" / "ltc.npz"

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


def physical_lobe(N, V, W, roughness) -> tuple[np.ndarray, np.ndarray]:
    """The physical model's specular per unit radiance for directions W, with F = 1, and the same
    times the Schlick weight (1 - V.H)^5 (F = f0 (1 - w) + w): D Vis N.W, 0 off the lit side."""
    alpha = np.maximum(np.asarray(roughness, dtype=np.float64) ** 2, ALPHA_MIN)  # broadcast to W's (...,)
    a2 = alpha * alpha
    NW = np.sum(N * W, axis=-1)
    H = _unit(W + V)
    NH = np.clip(np.sum(N * H, axis=-1), 0.0, 1.0)
    NV = np.abs(np.sum(N * V, axis=-1))
    lit = NW > TERMINATOR_EPS
    nl = np.where(lit, NW, 1.0)
    D = a2 / (math.pi * (NH * NH * (a2 - 1.0) + 1.0) ** 2)
    G = smith_g(nl, NV, a2)  # over 4 N.L N.V below, as exact/physical.py's reflected
    f = np.where(lit, D * G / (4.0 * np.maximum(NV, 1e-300)), 0.0)
    w = (1.0 - np.clip(np.abs(np.sum(V * H, axis=-1)), 0.0, 1.0)) ** 5
    return f, f * w


def exact_physical(P, N, V, light, roughness, n: int = 256, chunk: int = 64) -> np.ndarray:
    """(m, 2) the physical model's specular by brute-force quadrature, per unit radiance: its
    integral over the light with F = 1, and with the Schlick weight (the specular is
    f0 (a - b) + b). ``roughness`` a number or one a point."""
    q, dA = grid(light, n)
    nrm = frame(light.direction, light.up)[0]
    rough = np.broadcast_to(np.asarray(roughness, dtype=np.float64), (len(P),))
    out = np.zeros((len(P), 2))
    for i in range(0, len(P), chunk):
        d = q[None] - P[i : i + chunk, None]
        d2 = np.sum(d * d, axis=-1)
        W = d / np.sqrt(d2)[..., None]
        cos_l = np.maximum(-(W @ nrm), 0.0)
        f, fw = physical_lobe(N[i : i + chunk, None], V[i : i + chunk, None], W, rough[i : i + chunk, None])
        out[i : i + chunk, 0] = np.sum(f * cos_l / d2, axis=1) * dA
        out[i : i + chunk, 1] = np.sum(fw * cos_l / d2, axis=1) * dA
    front = (P - np.asarray(light.position)) @ nrm > 0.0
    return np.where(front[:, None], out, 0.0)


@functools.cache
def _ltc_table(lobe: str) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    with np.load(LTC_PATH) as z:
        return (z[f"{lobe}_matrix"].astype(np.float64), z[f"{lobe}_amplitude"].astype(np.float64),
                z[f"{lobe}_r"].astype(np.float64))  # fmt: skip


def ltc_width(model: str, shininess: float, blinn_exponent: float = 4.0, roughness=0.5):
    """The table's row coordinate: physical's roughness, the Phong family's (2 / (e + 2))^(1/4)."""
    if model == "physical":
        return np.asarray(roughness, dtype=np.float64)
    e = shininess if model == "phong" else blinn_exponent * shininess
    return (2.0 / (max(e, 0.0) + 2.0)) ** 0.25


def _bilinear(table: np.ndarray, y: np.ndarray, x: np.ndarray) -> np.ndarray:
    """table (n, n, c) at fractional nodes (y, x) in [0, n - 1], linearly between the four."""
    n = table.shape[0]
    y0 = np.clip(np.floor(y), 0, n - 2).astype(int)
    x0 = np.clip(np.floor(x), 0, n - 2).astype(int)
    fy, fx = (y - y0)[..., None], (x - x0)[..., None]
    top = table[y0, x0] * (1 - fx) + table[y0, x0 + 1] * fx
    bottom = table[y0 + 1, x0] * (1 - fx) + table[y0 + 1, x0 + 1] * fx
    return top * (1 - fy) + bottom * fy


LOBES = {"phong": "phong", "blinn-phong": "blinn", "physical": "ggx"}


def ltc(model, P, N, V, light, width) -> np.ndarray:
    """(m, 2): the linearly transformed cosines' integral over the light times the table's two
    amplitudes (the Phong family's specular per unit ks L is the first; physical's f0 (a - b) + b).
    ``width`` the lobe's (ltc_width), a number or one a point."""
    matrix, amplitude, r = _ltc_table(LOBES[model])
    n = len(r)
    NV = np.clip(np.sum(N * V, axis=1), 0.0, 1.0)
    x = np.sqrt(1.0 - NV) * (n - 1)
    w = np.broadcast_to(np.asarray(width, dtype=np.float64), (len(P),))
    y = (np.clip(w, r[0], 1.0) - r[0]) / (1.0 - r[0]) * (n - 1)
    m, amp = _bilinear(matrix, y, x), _bilinear(amplitude, y, x)
    # The frame: the view's tangent part first (any tangent where the view is the normal).
    T1 = V - N * np.sum(N * V, axis=1, keepdims=True)
    length = np.linalg.norm(T1, axis=1, keepdims=True)
    other = np.where(np.abs(N[:, :1]) < 0.9, np.cross(N, [1.0, 0.0, 0.0]), np.cross(N, [0.0, 1.0, 0.0]))
    T1 = np.where(length > 1e-6, T1 / np.maximum(length, 1e-300), _unit(other))
    T2 = np.cross(N, T1)
    local = np.stack([T1, T2, N], axis=1)  # (m, 3, 3): world to the fit's frame
    inv = np.zeros((len(P), 3, 3))
    inv[:, 0, 0], inv[:, 0, 2], inv[:, 2, 0], inv[:, 2, 2] = m[:, 0], m[:, 1], m[:, 2], m[:, 3]
    inv[:, 1, 1] = 1.0
    T = inv @ local
    v = np.einsum("mij,mkj->mki", T, polygon(light)[None] - P[:, None])
    integral = 0.5 * _clipped_sum(v, v[..., 2])[:, 2] / math.pi
    front = (P - np.asarray(light.position)) @ frame(light.direction, light.up)[0] > 0.0
    return np.where(front[:, None], np.maximum(integral, 0.0)[:, None] * amp, 0.0)
