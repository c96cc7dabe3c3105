"""High shininess under an area light: a lobe narrower than the gaps between sample points shows
each point as its own highlight, and the sampled method fails; the representative point holds
(a 1.2 x 0.8 light 0.6 above a floor, Phong a = 256, intensity 16, specular alone, 48x48 against a
128 x 128 quadrature; bench/scenes/area_lights.py, case high-shininess).

Measured on llvmpipe (RMSE, 8-bit steps): sampled-4 54, sampled-16 24, sampled-64 4.1,
representative 9.0. The guard: sampled-64 (or more), or the representative point at a tenth of
its cost per light.
"""

from __future__ import annotations

import pytest

from bench.scenes import area_lights as al


@pytest.fixture(scope="module")
def exact():
    return al.exact("high-shininess", 48, 128)


def test_sampling_fails_at_high_shininess(session, exact):
    err = {m: al.error_steps(session, "high-shininess", m, *exact, px=48) for m in al.METHODS}
    assert err["sampled-4"] > 40 and err["sampled-16"] > 15  # the failure, measured: 54, 24
    assert err["sampled-64"] < 6  # the guard: 4.1
    assert err["representative"] < 0.5 * err["sampled-16"]  # 9.0: the narrow lobe is its case
