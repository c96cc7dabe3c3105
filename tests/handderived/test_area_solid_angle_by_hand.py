"""The area lights' solid angle (lighthouse/reference_area_specular.solid_angle, which caps the
representative point's specular) against closed forms worked here: a disk of radius r seen on its
axis from height h subtends 2 pi (1 - h / sqrt(h^2 + r^2)); a rect of half-sides a and b seen on
its axis, 4 asin(a b / sqrt((a^2 + h^2)(b^2 + h^2))); any light far away, its area times the cosine
at it over the distance squared. The disk is a 256-gon (its area short of the circle's by 1e-4)."""

from __future__ import annotations

import math
from types import SimpleNamespace

import numpy as np
import pytest

from lighthouse.exact.area_specular import solid_angle


def disk(radius, position=(0.0, 0.0, 0.0), direction=(0.0, -1.0, 0.0)):
    return SimpleNamespace(type="disk", radius=radius, position=position, direction=direction, up=(0, 0, -1))


def rect(w, h, position=(0.0, 0.0, 0.0), direction=(0.0, -1.0, 0.0)):
    return SimpleNamespace(type="rect", size=(w, h), position=position, direction=direction, up=(0, 0, -1))


@pytest.mark.parametrize("r, h", [(0.5, 1.0), (2.0, 0.3), (0.1, 4.0)])
def test_a_disk_on_its_axis(r, h):
    want = 2 * math.pi * (1 - h / math.hypot(h, r))
    got = solid_angle(np.array([[0.0, -h, 0.0]]), disk(r))[0]
    assert got == pytest.approx(want, rel=2e-4)


@pytest.mark.parametrize("width, length, h", [(1.0, 1.0, 1.0), (3.0, 0.5, 0.25), (0.2, 0.4, 2.0)])
def test_a_rect_on_its_axis(width, length, h):
    a, b = width / 2, length / 2
    want = 4 * math.asin(a * b / math.sqrt((a * a + h * h) * (b * b + h * h)))
    got = solid_angle(np.array([[0.0, -h, 0.0]]), rect(width, length))[0]
    assert got == pytest.approx(want, rel=1e-9)


@pytest.mark.parametrize(
    "light", [disk(0.01, direction=(0.0, -1.0, 0.5)), rect(0.02, 0.01, direction=(0.3, -1.0, 0.0))]
)
def test_a_far_light_off_its_axis_is_its_area_times_the_cosine_over_d_squared(light):
    P = np.array([[1.5, -4.0, 0.7], [-2.0, -3.0, -1.0]])
    n = np.asarray(light.direction) / np.linalg.norm(light.direction)
    area = math.pi * light.radius**2 if light.type == "disk" else light.size[0] * light.size[1]
    d = P - np.asarray(light.position)
    dist = np.linalg.norm(d, axis=1)
    want = area * np.abs(d @ n) / dist / dist**2
    np.testing.assert_allclose(solid_angle(P, light), want, rtol=1e-3)


def test_the_solid_angle_does_not_depend_on_the_side_or_the_frame():
    P = np.array([[0.3, -1.0, 0.2]])
    flipped = solid_angle(-P, disk(0.7))  # the point mirrored through the light's plane and centre
    np.testing.assert_allclose(solid_angle(P, disk(0.7)), flipped, rtol=1e-12)
    turned = SimpleNamespace(**{**vars(rect(1.0, 0.6)), "up": (1, 0, 0)})  # the rect turned 90 degrees
    np.testing.assert_allclose(
        solid_angle(np.array([[0.3, -1.0, 0.0]]), turned),
        solid_angle(np.array([[0.0, -1.0, 0.3]]), rect(1.0, 0.6)),
        rtol=1e-12,
    )
