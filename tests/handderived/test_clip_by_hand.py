"""The nearest visible depth of triangles that cross the eye's plane (framing.nearest_visible_depth,
which clips each to the view frustum: the near plane is fitted to it), worked out by hand in eye
space (x, y, d), d the depth in front of the eye."""

from __future__ import annotations

import math

import numpy as np
import pytest

from lighthouse.scene.framing import _clip, nearest_visible_depth


def test_a_ramp_seen_orthographically_is_first_visible_where_it_enters_the_top_of_the_view():
    """The plane y = 3 - d from behind the eye (d = -1) to d = 6, in a view 2 high each side: it
    is inside the view where |3 - d| <= 2, from d = 1 (y = 2, the view's top) on."""
    tri = np.array([[[-1.0, 4.0, -1.0], [1.0, 4.0, -1.0], [0.0, -3.0, 6.0]]])
    assert nearest_visible_depth(tri, 10.0, 2.0, orthographic=True) == pytest.approx(1.0, abs=1e-12)


def test_a_floor_under_a_perspective_eye_is_first_visible_at_the_bottom_edge_of_the_view():
    """A floor 1 below the eye, from 10 behind it to 10 ahead, fov 90 (the view's half-height at
    depth d is d): it enters the view's bottom edge at d = 1; at fov 60, at 1 / tan 30."""
    floor = np.array(
        [
            [[-10.0, -1.0, -10.0], [10.0, -1.0, -10.0], [10.0, -1.0, 10.0]],
            [[-10.0, -1.0, -10.0], [10.0, -1.0, 10.0], [-10.0, -1.0, 10.0]],
        ]
    )
    assert nearest_visible_depth(floor, 1.0, 1.0, orthographic=False) == pytest.approx(1.0, abs=1e-12)
    t = math.tan(math.radians(30))
    assert nearest_visible_depth(floor, 2 * t, t, orthographic=False) == pytest.approx(1 / t, abs=1e-12)


def test_a_triangle_wholly_outside_the_view_is_never_visible():
    """Below the view's bottom everywhere in front of the eye (y = -3, the view 2 high)."""
    tri = np.array([[[-1.0, -3.0, -1.0], [1.0, -3.0, -1.0], [0.0, -3.0, 6.0]]])
    assert nearest_visible_depth(tri, 10.0, 2.0, orthographic=True) == math.inf


def test_clipping_a_square_by_two_planes_keeps_the_corner_between_them():
    """The square [0, 2]^2 (d = 1) where x >= 0.5 and y <= 1.5: the rectangle [0.5, 2] x [0, 1.5],
    its four corners in order (a polygon of four, so each edge is its vertex and the next)."""
    square = [np.array(v, dtype=float) for v in ([0, 0, 1], [2, 0, 1], [2, 2, 1], [0, 2, 1])]
    planes = [np.array([1.0, 0.0, 0.0, -0.5]), np.array([0.0, -1.0, 0.0, 1.5])]
    poly = np.array(_clip(square, planes))
    corners = {(0.5, 0.0), (2.0, 0.0), (2.0, 1.5), (0.5, 1.5)}
    assert {(round(x, 12), round(y, 12)) for x, y, _ in poly} == corners and len(poly) == 4
    x, y = poly[:, 0], poly[:, 1]
    assert abs(0.5 * np.sum(x * np.roll(y, -1) - np.roll(x, -1) * y)) == pytest.approx(1.5 * 1.5)
