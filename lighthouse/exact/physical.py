"""The physical model in the exact reference: glTF 2.0's metallic-roughness BRDF (its Appendix B,
with the height-correlated Smith visibility of the glTF Sample Viewer) times N.L, in float64.

Written from the specification's formulas, sharing only names with glsl/lib/physical.glsl: the
half vector and the visibility are computed here from the unnormalised sum and in the
G / (4 N.L N.V) form (the GLSL uses the pre-divided form), so a slip in one is not copied into the
other; tests/handderived/test_physical_by_hand.py checks both against values worked by hand.
"""

from __future__ import annotations

import numpy as np

DIELECTRIC_F0 = 0.04
ALPHA_MIN = 1e-3  # as the renderer's (scene/shading_models.py; tests/handderived checks they agree)


def _dot(a, b) -> np.ndarray:
    return np.sum(a * b, axis=-1, keepdims=True)


def smith_g(NL, NV, a2) -> np.ndarray:
    """The height-correlated Smith masking-shadowing G(L, V) of GGX (Heitz 2014, eq. 99):
    1 / (1 + Lambda(L) + Lambda(V)), Lambda(x) = (sqrt(1 + a^2 tan^2) - 1) / 2."""

    def lam(c):
        c2 = np.maximum(c * c, 1e-300)
        return 0.5 * (np.sqrt(1.0 + a2 * (1.0 - c2) / c2) - 1.0)

    return 1.0 / (1.0 + lam(NL) + lam(NV))


def reflected(
    N, V, L, NL, albedo, metallic: float, roughness: float, terminator: float, specular: bool = True
) -> np.ndarray:
    """f(L, V) N.L per unit radiance, (..., 3): zero where N.L <= ``terminator``; without
    ``specular``, the diffuse term alone (an area light's, whose specular is its method's)."""
    alpha = np.maximum(np.asarray(roughness, dtype=np.float64) ** 2, ALPHA_MIN)  # per point, with a map
    a2 = alpha * alpha
    s = L + V
    H = s / np.maximum(np.linalg.norm(s, axis=-1, keepdims=True), 1e-300)
    NH = np.maximum(_dot(N, H), 0.0)
    VH = np.clip(np.abs(_dot(V, H)), 0.0, 1.0)
    NV = np.abs(_dot(N, V))
    albedo = np.asarray(albedo, dtype=np.float64)
    c_diff = albedo * (1.0 - metallic)
    f0 = DIELECTRIC_F0 * (1.0 - metallic) + albedo * metallic
    F = f0 + (1.0 - f0) * (1.0 - VH) ** 5
    D = a2 / (np.pi * (NH * NH * (a2 - 1.0) + 1.0) ** 2)
    lit = np.greater(NL, terminator)
    safe_nl = np.where(lit, NL, 1.0)
    G = smith_g(safe_nl, NV, a2)
    vis = G / (4.0 * safe_nl * np.maximum(NV, 1e-300))
    f = (1.0 - F) * c_diff / np.pi + (F * D * vis if specular else 0.0)
    return np.where(lit, f * safe_nl, 0.0)


def ambient(albedo, metallic: float, ka: float) -> np.ndarray:
    """k_a c_diff, as the Phong family's k_a albedo."""
    return ka * np.asarray(albedo, dtype=np.float64) * (1.0 - metallic)
