"""A large area light close to the surface: sampling it with point lights fails, since each point's
1/d^2 is far from its cell's mean (a 3 x 3 light 0.25 above a floor; Phong a = 16, specular alone,
48x48 against a 128 x 128 quadrature; bench/scenes/area_lights.py, case large-close).

Measured on llvmpipe (RMSE, 8-bit steps): sampled-4 298, sampled-16 139, sampled-64 48 (it shrinks
as 1/N^0.7, slowly), representative 22. The guard: the representative point (its solid angle is
computed exactly, so a close light is no harder than a far one), or shading.area_samples far beyond
64 (each quadrupling about halves the error).
"""

from __future__ import annotations

import pytest

from bench.scenes import area_lights as al


@pytest.fixture(scope="module")
def exact():
    return al.exact("large-close", 48, 128)


def test_sampling_fails_for_a_large_light_close_by(session, exact):
    err = {m: al.error_steps(session, "large-close", m, *exact, px=48) for m in al.METHODS}
    assert err["sampled-16"] > 100 and err["sampled-64"] > 30  # the failure, measured: 139, 48
    assert err["sampled-64"] < 0.5 * err["sampled-16"]  # more samples help, slowly
    assert err["representative"] < 30 < err["sampled-64"]  # the guard: 22
