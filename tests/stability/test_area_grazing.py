"""A grazing view of an area light's reflection: the representative point fails, since the lobe
seen at a grazing angle is cut by the horizon and stretched, and one direction times a solid angle
(capped at the lobe's) cannot say how much of it the light fills (camera 0.35 above a floor, the
reflection 10 degrees above it; Phong a = 16, specular alone, 48x48 against a 128 x 128
quadrature; bench/scenes/area_lights.py, case grazing).

Measured on llvmpipe (RMSE, 8-bit steps): representative 13.1, sampled-4 0.42, sampled-16 0.09,
sampled-64 0.02. The guard: area_method: sampled (16 is within a tenth of a step here).
"""

from __future__ import annotations

import pytest

from bench.scenes import area_lights as al


@pytest.fixture(scope="module")
def exact():
    return al.exact("grazing", 48, 128)


def test_the_representative_point_fails_at_grazing_angles(session, exact):
    err = {m: al.error_steps(session, "grazing", m, *exact, px=48) for m in ("representative", "sampled-16")}
    assert err["representative"] > 8  # the failure, measured: 13.1
    assert err["sampled-16"] < 0.3  # the guard: 0.09
