"""The reference's texture reading worked by hand at the values a cruder version would get wrong:
sRGB's linear segment (8-bit values 1 to 10, where 1/12.92 and the power curve differ by 15%),
alpha at mid-grey, clamping above the top row, and the primitives' coordinates from a point's
direction alone (a radius other than 1 exposes any use of y where y / r is meant)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from lighthouse.exact.textures import alpha_texels, linear_texels, primitive_uv, sample, srgb_decode


def test_srgb_decodes_by_its_two_pieces():
    # 5/255 = 0.0196 is on the linear piece: 0.0196 / 12.92 = 0.001518 (the power curve gives 0.00173)
    assert srgb_decode(np.array(5 / 255)) == pytest.approx(5 / 255 / 12.92, rel=1e-12)
    assert srgb_decode(np.array(5 / 255)) == pytest.approx(0.0015176, rel=1e-4)
    # 128/255 on the power piece: ((0.50196 + 0.055) / 1.055) ^ 2.4 = 0.21586
    assert srgb_decode(np.array(128 / 255)) == pytest.approx(0.2158605, rel=1e-6)
    # the pieces meet at 0.04045 to within 1e-8 (either side may take the joint)
    lo, hi = 0.04045 / 12.92, ((0.04045 + 0.055) / 1.055) ** 2.4
    assert abs(lo - hi) < 1e-8 and srgb_decode(np.array(0.04045)) == pytest.approx(lo, abs=1e-8)


def test_texels_decode_colour_but_not_alpha():
    rgba = np.array([[[5, 128, 255, 128]]], dtype=np.uint8)
    np.testing.assert_allclose(linear_texels(rgba)[0, 0], [0.0015176, 0.2158605, 1.0], rtol=1e-4)
    assert alpha_texels(rgba)[0, 0, 0] == pytest.approx(128 / 255, rel=1e-12)  # 0.50196, not 0.5


def test_clamp_holds_the_top_row_above_its_centre():
    """Two rows (red at the top, blue below): at v = 1, above the top row's centre (v = 0.75), clamp
    is the top row alone; repeat blends in the bottom row (its neighbour across the edge)."""
    texels = np.array([[[1.0, 0, 0]], [[0, 0, 1.0]]])
    at_top = np.array([[0.5, 1.0]])
    np.testing.assert_array_equal(sample(texels, at_top, "clamp"), [[1.0, 0, 0]])
    np.testing.assert_allclose(sample(texels, at_top, "repeat"), [[0.5, 0, 0.5]])


@pytest.mark.parametrize("radius", [0.5, 2.0])
def test_the_spheres_coordinates_depend_on_direction_alone(radius):
    """At latitude 30 degrees and longitude 90 degrees (toward +x): the UV sphere's v = 1 - 60/180,
    the icosphere's v = 1/2 + 30/180; both u = 1/4 (a quarter turn from +z)."""
    d = np.array([[math.cos(math.pi / 6), 0.5, 0.0]])
    np.testing.assert_allclose(primitive_uv("sphere", radius * d), [[0.25, 2 / 3]], atol=1e-15)
    np.testing.assert_allclose(primitive_uv("icosphere", radius * d), [[0.75, 2 / 3]], atol=1e-15)


def test_the_centre_of_a_sphere_is_its_equator():
    """No direction: the guard's choice, the equator at longitude 0, finite (not NaN)."""
    np.testing.assert_array_equal(primitive_uv("sphere", np.zeros((1, 3))), [[0.0, 0.5]])


def test_a_shape_without_coordinates_says_so():
    with pytest.raises(ValueError, match=r"^no texture coordinates for 'cube'$"):
        primitive_uv("cube", np.zeros((1, 3)))
