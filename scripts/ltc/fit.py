"""Fit the linearly transformed cosine tables of shading.area_method: ltc (Heitz et al. 2016) for
the three specular lobes lighthouse draws, in NumPy: `make ltc` writes lighthouse/data/ltc.npz.

A lobe f(L) (per unit radiance, over directions L toward the light, in the frame where the normal
is +z and the view V = (sin t, 0, cos t)) is approximated by |f| D(L), |f| its integral over the
sphere and D the clamped cosine D_o(w) = max(w.z, 0) / pi seen through a 3x3 matrix M:
D(L) = D_o(M^-1 L / |M^-1 L|) |det M^-1| / |M^-1 L|^3. Its integral over a polygon is then D_o's
over the polygon transformed by M^-1 (the closed form of lib/area_lights.glsl), cut at z = 0.

The lobes, each exactly as its model's GLSL evaluates it (shading_models.py's names):
  phong   (R.L)^e, R the reflected view, where N.L > 1e-5;
  blinn   (N.H)^n, n = blinn_exponent * shininess, where N.L > 1e-5;
  ggx     D(H) Vis(L, V) N.L of glsl/lib/physical.glsl (height-correlated Smith) with F = 1, and
          a second amplitude |f|_w, the integral of the same times the Schlick weight
          w = (1 - V.H)^5: as F = f0 (1 - w) + w, the specular is f0 (|f| - |f|_w) + |f|_w.
The table is indexed by a lobe width r in [r_min, 1] and t = sqrt(1 - cos(view)) in [0, 1], on
nodes (N of each): ggx's r is the perceptual roughness (alpha = r^2); phong's and blinn's the
exponent's, e = 2 / r^4 - 2 (the Beckmann alpha of a Phong exponent, squared). Each cell's M is
Heitz's isotropic form: the lobe's mean direction Z (in the x-z plane) and
M = [X Y Z] [[m11, 0, m13], [0, m22, 0], [0, 0, 1]], fitted by Nelder-Mead to the cube of the
difference between D and f / |f|, estimated by multiple importance sampling of f's own sampling
and D's (fixed stratified points: the fit is deterministic). Each cell starts from the one before
(rough to sharp, normal to grazing).

Stored (float32): matrix[lobe] (N, N, 4), M^-1's entries (m00, m02, m20, m22) over m11 (its scale
does not change the integral), and amplitude[lobe] (N, N, 2): |f| and |f|_w (phong, blinn: |f|
twice), each over the fraction of D above the horizon (mass_above); error[lobe] (N, N): each
cell's L1 distance between D and f / |f| over the sphere (0 is exact, 2 disjoint), by quadrature
(sphere_l1), not the fit's own estimate.
"""

from __future__ import annotations

import argparse
import json
import math
import time
from pathlib import Path

import numpy as np
from scipy.optimize import minimize

EPS = 1e-5  # the GLSL's TERMINATOR_EPS: no lobe below N.L = 1e-5
ALPHA_MIN = 1e-3  # physical.glsl's PHYSICAL_ALPHA_MIN
R_MIN = {"ggx": math.sqrt(ALPHA_MIN), "phong": 0.05, "blinn": 0.05}
COS_MIN = 1e-3  # the grazing node: cos(view) = 0 has no frame


def exponent(r):
    """phong's and blinn's exponent at width r."""
    return 2.0 / np.asarray(r, dtype=np.float64) ** 4 - 2.0


def width_of_exponent(e):
    """The inverse: r = (2 / (e + 2))^(1/4)."""
    return (2.0 / (np.asarray(e, dtype=np.float64) + 2.0)) ** 0.25


def _unit(v):
    return v / np.linalg.norm(v, axis=-1, keepdims=True)


def lobe(kind: str, r: float, V: np.ndarray, L: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(f, f times the Schlick weight (1 - V.H)^5) at directions L (..., 3)."""
    z = L[..., 2]
    lit = z > EPS
    H = _unit(L + V)
    w = (1.0 - np.clip(np.sum(V * H, axis=-1), 0.0, 1.0)) ** 5
    if kind == "phong":
        R = np.array([-V[0], -V[1], V[2]])
        f = np.clip(L @ R, 0.0, 1.0) ** exponent(r)
    elif kind == "blinn":
        f = np.clip(H[..., 2], 0.0, 1.0) ** exponent(r)
    else:
        alpha = max(r * r, ALPHA_MIN)
        a2 = alpha * alpha
        nh = np.clip(H[..., 2], 0.0, 1.0)
        d = nh * nh * (a2 - 1.0) + 1.0
        D = a2 / (math.pi * d * d)
        nl = np.maximum(z, EPS)
        nv = V[2]
        vis = 0.5 / (nl * math.sqrt(nv * nv * (1 - a2) + a2) + nv * np.sqrt(nl * nl * (1 - a2) + a2))
        f = D * vis * nl
    f = np.where(lit, f, 0.0)
    return f, f * w


def _points(n: int, seed: int) -> np.ndarray:
    """(n*n, 2) jittered stratified points in [0, 1)^2 (a fixed seed: the fit is deterministic)."""
    rng = np.random.default_rng(seed)
    i, j = np.meshgrid(np.arange(n), np.arange(n), indexing="ij")
    return ((np.stack([i.ravel(), j.ravel()], -1) + rng.random((n * n, 2))) / n).astype(np.float64)


def _around(axis: np.ndarray, u: np.ndarray, k: float) -> tuple[np.ndarray, np.ndarray]:
    """Directions with pdf (k + 1) / (2 pi) (axis.L)^k over axis's hemisphere, and that pdf."""
    c = u[:, 0] ** (1.0 / (k + 1.0))
    s = np.sqrt(np.maximum(1.0 - c * c, 0.0))
    p = 2.0 * math.pi * u[:, 1]
    t1 = _unit(np.cross(axis, [0.0, 1.0, 0.0]) if abs(axis[1]) < 0.9 else np.cross(axis, [1.0, 0.0, 0.0]))
    t2 = np.cross(axis, t1)
    L = s[:, None] * np.cos(p)[:, None] * t1 + s[:, None] * np.sin(p)[:, None] * t2 + c[:, None] * axis
    return L, (k + 1.0) / (2.0 * math.pi) * c**k


def _pdf_around(axis, L, k):
    return (k + 1.0) / (2.0 * math.pi) * np.clip(L @ axis, 0.0, None) ** k


def lobe_sampler(kind: str, r: float, V: np.ndarray):
    """(sample(u) -> L, pdf(L)): f's own importance sampling (each lobe's power cosine; ggx's D)."""
    if kind == "phong":
        R = np.array([-V[0], -V[1], V[2]])
        k = float(exponent(r))
        return (lambda u: _around(R, u, k)[0]), (lambda L: _pdf_around(R, L, k))
    if kind == "blinn":
        k = float(exponent(r))
        z = np.array([0.0, 0.0, 1.0])

        def sample_b(u):
            H = _around(z, u, k)[0]
            return 2.0 * (H @ V)[:, None] * H - V

        def pdf_b(L):
            H = _unit(L + V)
            return _pdf_around(z, H, k) / np.maximum(4.0 * np.abs(H @ V), 1e-12)

        return sample_b, pdf_b
    alpha = max(r * r, ALPHA_MIN)
    a2 = alpha * alpha

    def sample_g(u):
        c2 = (1.0 - u[:, 0]) / (1.0 + (a2 - 1.0) * u[:, 0])
        c, s = np.sqrt(c2), np.sqrt(np.maximum(1.0 - c2, 0.0))
        p = 2.0 * math.pi * u[:, 1]
        H = np.stack([s * np.cos(p), s * np.sin(p), c], -1)
        return 2.0 * (H @ V)[:, None] * H - V

    def pdf_g(L):
        H = _unit(L + V)
        nh = np.clip(H[..., 2], 0.0, 1.0)
        d = nh * nh * (a2 - 1.0) + 1.0
        return a2 / (math.pi * d * d) * nh / np.maximum(4.0 * np.abs(H @ V), 1e-12)

    return sample_g, pdf_g


def ltc_matrix(frame: np.ndarray, p: np.ndarray) -> np.ndarray:
    m11, m22, m13 = math.exp(p[0]), math.exp(p[1]), p[2]
    return frame @ np.array([[m11, 0.0, m13], [0.0, m22, 0.0], [0.0, 0.0, 1.0]])


def ltc_eval(Minv: np.ndarray, L: np.ndarray) -> np.ndarray:
    """D(L) for directions L (..., 3)."""
    lo = L @ Minv.T
    n = np.linalg.norm(lo, axis=-1)
    return np.maximum(lo[..., 2] / n, 0.0) / math.pi * abs(np.linalg.det(Minv)) / n**3


def ltc_sample(M: np.ndarray, u: np.ndarray) -> np.ndarray:
    """D's own sampling: a cosine-distributed direction through M."""
    s, p = np.sqrt(u[:, 0]), 2.0 * math.pi * u[:, 1]
    w = np.stack([s * np.cos(p), s * np.sin(p), np.sqrt(np.maximum(1.0 - u[:, 0], 0.0))], -1)
    return _unit(w @ M.T)


class Cell:
    """One table cell's lobe: its samples, amplitudes and mean direction, fixed for the fit."""

    def __init__(self, kind: str, r: float, cos_v: float, u_fit: np.ndarray, u_check: np.ndarray) -> None:
        self.kind, self.r = kind, r
        self.V = np.array([math.sqrt(1.0 - cos_v * cos_v), 0.0, cos_v])
        self.sample, self.pdf = lobe_sampler(kind, r, self.V)
        self.u_fit, self.u_check = u_fit, u_check
        L = self.sample(u_fit)
        f, fw = lobe(kind, r, self.V, L)
        pdf = self.pdf(L)
        ok = pdf > 0
        self.norm = float(np.mean(np.where(ok, f / np.where(ok, pdf, 1.0), 0.0)))
        self.norm_w = float(np.mean(np.where(ok, fw / np.where(ok, pdf, 1.0), 0.0)))
        # The mean direction, the frame's Z, kept in the x-z plane (the lobe's plane of symmetry).
        mean = np.sum(np.where(ok, f / np.where(ok, pdf, 1.0), 0.0)[:, None] * L, axis=0)
        mean[1] = 0.0
        Z = mean / np.linalg.norm(mean) if np.linalg.norm(mean) > 0 else np.array([0.0, 0.0, 1.0])
        if Z[2] < 1e-4:  # keep the mean just above the horizon
            Z = _unit(np.array([Z[0], 0.0, 1e-4]))
        X = np.array([Z[2], 0.0, -Z[0]])
        self.frame = np.stack([X, np.array([0.0, 1.0, 0.0]), Z], axis=1)
        self.lobe_L = L
        self.lobe_f = f / self.norm if self.norm > 0 else f
        self.lobe_pdf = pdf

    def error(self, p: np.ndarray, u: np.ndarray | None = None, power: int = 3) -> float:
        """MIS estimate of the integral of |D - f/|f||^power (balance heuristic, both sample sets)."""
        M = ltc_matrix(self.frame, p)
        Minv = np.linalg.inv(M)
        if u is None:
            L1, f1, p1 = self.lobe_L, self.lobe_f, self.lobe_pdf
            u = self.u_fit
        else:
            L1 = self.sample(u)
            f1 = lobe(self.kind, self.r, self.V, L1)[0] / self.norm
            p1 = self.pdf(L1)
        L2 = ltc_sample(M, u)
        f2 = lobe(self.kind, self.r, self.V, L2)[0] / self.norm
        d1, d2 = ltc_eval(Minv, L1), ltc_eval(Minv, L2)
        p2 = self.pdf(L2)
        total = 0.0
        for d, f, pl, pd in ((d1, f1, p1, d1), (d2, f2, p2, d2)):
            den = pl + pd
            good = den > 0
            total += float(np.sum(np.where(good, np.abs(d - f) ** power / np.where(good, den, 1.0), 0.0)))
        return total / len(u)

    def fit(self, start: np.ndarray) -> np.ndarray:
        res = minimize(
            self.error, start, method="Nelder-Mead", options={"xatol": 1e-5, "fatol": 1e-9, "maxiter": 600}
        )
        return res.x


def sphere_l1(kind: str, r: float, V: np.ndarray, Minv: np.ndarray, axis: np.ndarray, k: int = 600) -> float:
    """The L1 distance between D and f / |f| over the sphere by quadrature in polar coordinates
    about ``axis`` (the lobe's mean), theta = pi u^2 on k nodes (dense at the lobe however narrow),
    2k nodes in phi: not the fit's own estimate, so it measures the fit."""
    u = (np.arange(k) + 0.5) / k
    theta, d_theta = math.pi * u * u, 2.0 * math.pi * u / k
    phi = (np.arange(2 * k) + 0.5) / (2 * k) * 2.0 * math.pi
    th, ph = np.meshgrid(theta, phi, indexing="ij")
    t1 = _unit(np.cross(axis, [0.0, 1.0, 0.0]) if abs(axis[1]) < 0.9 else np.cross(axis, [1.0, 0.0, 0.0]))
    t2 = np.cross(axis, t1)
    s = np.sin(th)[..., None]
    L = (
        s * np.cos(ph)[..., None] * t1 + s * np.sin(ph)[..., None] * t2 + np.cos(th)[..., None] * axis
    ).reshape(-1, 3)
    dw = (np.sin(th) * d_theta[:, None] * (math.pi / k)).reshape(-1)
    f = lobe(kind, r, V, L)[0]
    norm = float(np.sum(f * dw))
    return float(np.sum(np.abs(ltc_eval(Minv, L) - f / norm) * dw))


def mass_above(Minv: np.ndarray) -> float:
    """The fraction of an LTC's distribution above the normal's horizon: the clamped cosine's
    integral over M^-1 of the half-space L.z > 0, the hemisphere about n = M's third row at angle
    a from z, which is (1 + cos a) / 2 (a tilted plane's share of a uniform sky)."""
    n = np.linalg.inv(Minv)[2]
    return 0.5 * (1.0 + n[2] / np.linalg.norm(n))


def fit_lobe(kind: str, n: int, samples: int, log=print) -> dict[str, np.ndarray]:
    rs = R_MIN[kind] + (1.0 - R_MIN[kind]) * np.arange(n) / (n - 1)
    ts = np.arange(n) / (n - 1)
    cos_v = np.maximum(1.0 - ts * ts, COS_MIN)
    u_fit, u_check = _points(samples, 1), _points(samples, 2)
    matrix = np.zeros((n, n, 4))
    amplitude = np.zeros((n, n, 2))
    error = np.zeros((n, n))
    first = np.array([0.0, 0.0, 0.0])
    for i in reversed(range(n)):  # rough to sharp: each row starts from the row before's first cell
        p = first.copy()
        for j in range(n):
            cell = Cell(kind, float(rs[i]), float(cos_v[j]), u_fit, u_check)
            if j == 0 and i == n - 1:
                p = np.array([0.0, 0.0, 0.0])
            p = cell.fit(p)
            if j == 0:
                first = p.copy()
            Minv = np.linalg.inv(ltc_matrix(cell.frame, p))
            Minv = Minv / Minv[1, 1]
            matrix[i, j] = (Minv[0, 0], Minv[0, 2], Minv[2, 0], Minv[2, 2])
            # The LTC's mass below the horizon (up to 6% here) is never inside a light above it:
            # the amplitude is renormalised to the mass above, so a light filling the hemisphere
            # reflects the lobe's whole energy (without, every case lost 3 to 4% of it).
            above = mass_above(Minv)
            amplitude[i, j] = np.array((cell.norm, cell.norm_w if kind == "ggx" else cell.norm)) / above
            error[i, j] = sphere_l1(kind, float(rs[i]), cell.V, Minv, cell.frame[:, 2])
        log(f"{kind} r={rs[i]:.3f}: L1 error {error[i].min():.3f}..{error[i].max():.3f}")
    return {"matrix": matrix, "amplitude": amplitude, "error": error, "r": rs, "t": ts}


def main(argv=None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--size", type=int, default=32, help="nodes along each axis")
    ap.add_argument("--samples", type=int, default=48, help="the fit's stratified points, a side")
    ap.add_argument("--lobes", default="phong,blinn,ggx")
    ap.add_argument("--out", type=Path, default=Path("lighthouse/data/ltc.npz"))
    args = ap.parse_args(argv)
    arrays, summary = {}, {}
    for kind in args.lobes.split(","):
        t0 = time.perf_counter()
        fit = fit_lobe(kind, args.size, args.samples)
        for key, value in fit.items():
            arrays[f"{kind}_{key}"] = value.astype(np.float32)
        e = fit["error"]
        summary[kind] = {
            "median_l1": float(np.median(e)),
            "max_l1": float(e.max()),
            "seconds": round(time.perf_counter() - t0, 1),
        }
        print(kind, summary[kind])
    arrays["meta"] = np.array(json.dumps({"size": args.size, "samples": args.samples, "fit": summary}))
    args.out.parent.mkdir(parents=True, exist_ok=True)
    np.savez_compressed(args.out, **arrays)
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
