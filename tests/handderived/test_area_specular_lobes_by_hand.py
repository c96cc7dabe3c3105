"""The exact area specular's two lobes, worked by hand: a light so small (1 mm square at 1 m) that
its integral is its one direction's lobe times its solid angle, A cos / d^2 (measured: within
2.1e-5 relatively at the highest exponent here, 3e-7 at the lowest; the bound is 5e-5).

The point P is at the origin with N = +z, the light straight above it facing down, and the eye 40
degrees off the normal in the xz plane. Then R.W = cos 40 degrees (Phong: R is V mirrored about N)
and N.H = cos 20 degrees (Blinn-Phong: H halves W and V), so the lobes are cos(40)^s and
cos(20)^(b s)."""

from __future__ import annotations

import inspect
import math
from types import SimpleNamespace

import numpy as np
import pytest

from lighthouse.exact import area_specular
from lighthouse.scene.model import Shading

SIDE = 1e-3
LIGHT = SimpleNamespace(
    type="rect", size=(SIDE, SIDE), position=(0.0, 0.0, 1.0), direction=(0.0, 0.0, -1.0), up=(0, 1, 0)
)
P, N = np.zeros((1, 3)), np.array([[0.0, 0.0, 1.0]])
THETA = math.radians(40.0)
V = np.array([[math.sin(THETA), 0.0, math.cos(THETA)]])


@pytest.mark.parametrize("shininess", [8.0, 30.0])
def test_phong_is_the_reflection_lobe_times_the_solid_angle(shininess):
    got = area_specular.exact("phong", P, N, V, LIGHT, shininess, n=4)[0]
    assert got == pytest.approx(math.cos(THETA) ** shininess * SIDE**2, rel=5e-5, abs=0)


@pytest.mark.parametrize(("shininess", "b"), [(8.0, 4.0), (8.0, 2.0), (30.0, 4.0)])
def test_blinn_phong_is_the_half_vector_lobe_to_b_times_the_shininess(shininess, b):
    got = area_specular.exact("blinn-phong", P, N, V, LIGHT, shininess, b, n=4)[0]
    assert got == pytest.approx(math.cos(THETA / 2) ** (b * shininess) * SIDE**2, rel=5e-5, abs=0)


def test_the_references_blinn_exponent_defaults_to_the_scenes():
    """A reference called without b must agree with a scene that does not set shading.blinn_exponent:
    cos(20)^(4 x 8) by default."""
    want = Shading().blinn_exponent
    assert want == 4.0
    for f in (area_specular.lobe, area_specular.exact, area_specular.sampled, area_specular.representative):
        assert inspect.signature(f).parameters["blinn_exponent"].default == want, f.__name__
    got = area_specular.exact("blinn-phong", P, N, V, LIGHT, 8.0, n=4)[0]
    assert got == pytest.approx(math.cos(THETA / 2) ** 32 * SIDE**2, rel=5e-5, abs=0)
