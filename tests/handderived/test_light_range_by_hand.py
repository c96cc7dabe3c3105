"""A light's ``range``, worked out by hand on the floor (N = +Y): the attenuation times the window
clamp(1 - (d/range)^4, 0, 1)^2 (docs/conventions.md), so the light fades smoothly to exactly 0 at
``range`` and adds nothing beyond it."""

from __future__ import annotations

import math

import numpy as np

from tests.handderived.floor import point_light, render_floor, world_points

N = np.array([0.0, 1.0, 0.0])
ALBEDO = np.array([0.8, 0.6, 1.0])
WHITE = "{color: [0.8, 0.6, 1.0], ka: 0, kd: 1, ks: 0}"
TOL = dict(rtol=2e-4, atol=2e-5)  # float32 shading, as in test_lights_by_hand.py


def test_point_light_with_range_2_over_the_floor(session):
    pos = [0.3, 0.8, -0.2]
    img = render_floor(
        session,
        "{type: point, position: [0.3, 0.8, -0.2], color: [1, 0.5, 0.25], intensity: 1.5, "
        "attenuation: [1, 0.2, 0.3], range: 2}",
        WHITE,
        "lambert",
    )
    L, d = point_light(pos, world_points())
    d = d[..., 0]
    window = np.clip(1 - (d / 2) ** 4, 0, 1) ** 2
    att = 1 / (1 + 0.2 * d + 0.3 * d**2)
    expected = 1.5 * np.array([1, 0.5, 0.25]) * ALBEDO * (att * window * (L @ N))[..., None]
    np.testing.assert_allclose(img, expected, **TOL)
    # Straight below the light, d = 0.8: attenuation 1 / 1.352, window (1 - 0.4^4)^2 = 0.94946, N.L = 1,
    # red 1.5 * 0.8 / 1.352 * 0.94946 = 0.8427; the nearest pixel centre is within 0.06 of that point.
    assert math.isclose(img[..., 0].max(), 0.8427, rel_tol=5e-3)
    beyond = d > 2 + 1e-4  # 2 in the floor's plane: the horizontal distance sqrt(4 - 0.64) = 1.833
    assert beyond.mean() > 0.2 and np.all(img[beyond] == 0.0)  # exactly nothing, not a dim tail
    fading = (window > 0.05) & (window < 0.5)
    assert fading.mean() > 0.05  # the smooth part of the window is in the image too
    # Without the window those pixels would be lit: the range, not the attenuation, darkens them.
    unwindowed = 1.5 * 0.5 * 0.6 * (att * (L @ N))
    assert unwindowed[beyond].min() > 0.01


def test_the_window_at_hand_picked_distances():
    """The formula itself, at d/range = 0, 1/2, 0.9, 1 and 1.5: 1, (15/16)^2, (1 - 0.6561)^2, 0, 0."""

    def window(x):
        return min(max(1 - x**4, 0.0), 1.0) ** 2

    assert window(0.0) == 1.0
    assert math.isclose(window(0.5), (15 / 16) ** 2)
    assert math.isclose(window(0.9), 0.3439**2)
    assert window(1.0) == 0.0 and window(1.5) == 0.0
