"""KHR_texture_transform worked by hand at points with both coordinates non-zero (at a corner
such as (1, 0) the rotation's v terms vanish, and a sign there goes unseen), with a scale that
differs between u and v, and with each field left out (the extension's defaults: offset (0, 0),
rotation 0, scale (1, 1)).

uv' = T R S uv, by rows: u' = cos r sx u + sin r sy v + ox, v' = -sin r sx u + cos r sy v + oy."""

from __future__ import annotations

import math

import numpy as np
import pytest

from lighthouse.scene.gltf_read import texture_transform

UV = np.array([[0.25, 0.5], [1.0, 2.0]])


def test_a_scale_that_differs_between_u_and_v():
    got = texture_transform(UV, {"scale": [2.0, 0.5]})
    np.testing.assert_allclose(got, [[0.5, 0.25], [2.0, 1.0]], atol=1e-15)


def test_an_offset_alone():
    got = texture_transform(UV, {"offset": [0.25, -0.5]})
    np.testing.assert_allclose(got, [[0.5, 0.0], [1.25, 1.5]], atol=1e-15)


def test_a_quarter_turn_alone_takes_u_to_minus_v():
    """cos = 0, sin = 1: (u, v) goes to (v, -u)."""
    got = texture_transform(UV, {"rotation": math.pi / 2})
    np.testing.assert_allclose(got, [[0.5, -0.25], [2.0, -1.0]], atol=1e-15)


def test_all_three_in_the_order_t_r_s():
    """30 degrees, scale (2, 0.5), offset (0.25, -0.5), at (0.25, 0.5): S gives (0.5, 0.25); R gives
    (0.5 cos + 0.25 sin, -0.5 sin + 0.25 cos) = (0.55801, -0.03349); T adds the offset."""
    c, s = math.cos(math.pi / 6), math.sin(math.pi / 6)
    got = texture_transform(UV[:1], {"scale": [2.0, 0.5], "rotation": math.pi / 6, "offset": [0.25, -0.5]})
    want = [0.5 * c + 0.25 * s + 0.25, -0.5 * s + 0.25 * c - 0.5]
    np.testing.assert_allclose(got[0], want, atol=1e-15)
    assert want == pytest.approx([0.808013, -0.533494], abs=1e-6)


def test_an_empty_transform_is_the_identity():
    np.testing.assert_array_equal(texture_transform(UV, {}), UV)
