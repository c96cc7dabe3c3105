"""The physical BRDF where the light and the eye are far apart: 75 degrees on either side of the
normal, 150 degrees between them, so |L + V| = 2 cos 75 = 0.518 and the half vector is L + V
divided by that length (not by 1, which a bound on the division could quietly become).

In that plane H = N: N.H = 1, V.H = N.L = N.V = c = cos 75. For a metal (c_diff = 0, F0 its colour)
of roughness 0.5 (alpha^2 = 1/16): F = F0 + (1 - F0)(1 - c)^5, D = 1 / (pi alpha^2), and the
height-correlated Vis = 1/2 / (2 c sqrt(c^2 (1 - alpha^2) + alpha^2)); f N.L = F D Vis c."""

from __future__ import annotations

import math

import numpy as np

from lighthouse.exact.physical import reflected


def test_a_metal_lit_and_seen_at_seventy_five_degrees():
    c, s = math.cos(math.radians(75)), math.sin(math.radians(75))
    N, L, V = np.array([0.0, 0, 1]), np.array([s, 0, c]), np.array([-s, 0, c])
    f0 = np.array([0.8, 0.6, 0.4])
    a2 = 0.0625
    F = f0 + (1 - f0) * (1 - c) ** 5
    D = 1 / (math.pi * a2)
    vis = 0.5 / (2 * c * math.sqrt(c * c * (1 - a2) + a2))
    got = reflected(N, V, L, np.float64(c), f0, 1.0, 0.5, 1e-5)
    np.testing.assert_allclose(got, F * D * vis * c, rtol=1e-12)
    assert np.linalg.norm(L + V) < 0.52


def test_a_dielectric_there_adds_its_diffuse():
    """Metallic 0: F0 = 0.04, c_diff the colour; f N.L = ((1 - F) c_diff / pi + F D Vis) c."""
    c, s = math.cos(math.radians(75)), math.sin(math.radians(75))
    N, L, V = np.array([0.0, 0, 1]), np.array([s, 0, c]), np.array([-s, 0, c])
    colour, a2 = np.array([0.5, 0.25, 0.125]), 0.0625
    F = 0.04 + 0.96 * (1 - c) ** 5
    D, vis = 1 / (math.pi * a2), 0.5 / (2 * c * math.sqrt(c * c * (1 - a2) + a2))
    got = reflected(N, V, L, np.float64(c), colour, 0.0, 0.5, 1e-5)
    np.testing.assert_allclose(got, ((1 - F) * colour / math.pi + F * D * vis) * c, rtol=1e-12)
