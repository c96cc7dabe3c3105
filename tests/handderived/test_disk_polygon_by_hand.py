"""The polygon a disk light is integrated as (glsl/lib/area_lights.glsl area_vertex, EDGES =
32 in scene/lights/disk.py): the regular 32-gon of the disk's area, its vertices at
R = r sqrt(2 pi / (n sin(2 pi / n))) = 1.0032 r (docs/conventions.md), not the inscribed one
(R = r, 0.64% short of the disk's area), whose far-field light would be 0.64% short.

Straight below the centre of a regular n-gon of circumradius R at height h, Lambert's sum
F = 1/2 sum_i theta_i g_i has n equal edges: each subtends theta = acos((R^2 cos(2 pi/n) + h^2) /
(R^2 + h^2)) at the point, and its plane's normal g (through the point and the edge, whose middle
is at the apothem a = R cos(pi/n) from the axis) meets the floor's normal at g . N = a / sqrt(a^2 + h^2).
So the projected solid angle is n/2 theta a / sqrt(a^2 + h^2), a function of R alone (the polygon's
turn about its axis does not change it). Read back from the render at three heights, it gives the
vertices' R, and the polygon's area 1/2 n R^2 sin(2 pi / n) must be the disk's, pi r^2.
"""

from __future__ import annotations

import math

import pytest

from lighthouse.scene import resolve, scene_from_text
from tests.handderived.floor import SCENE, world_points

EDGES = 32
ALBEDO_R, RADIANCE_R = 0.8, 1.0  # red: albedo 0.8, light colour 1 and intensity 1
WHITE = "{color: [0.8, 0.6, 1.0], ka: 0, kd: 1, ks: 0}"
ROW, COL = 24, 32  # the pixel whose floor point the disk is centred above


def on_axis(R: float, h: float, n: int = EDGES) -> float:
    """The projected solid angle of the regular n-gon of circumradius R, h above the point below its centre."""
    theta = math.acos((R * R * math.cos(2 * math.pi / n) + h * h) / (R * R + h * h))
    a = R * math.cos(math.pi / n)
    return n / 2 * theta * a / math.sqrt(a * a + h * h)


def circumradius(value: float, h: float) -> float:
    """The R whose on-axis value is ``value`` (on_axis grows with R: bisection)."""
    lo, hi = 0.0, 10.0
    for _ in range(200):
        mid = (lo + hi) / 2
        lo, hi = (mid, hi) if on_axis(mid, h) < value else (lo, mid)
    return (lo + hi) / 2


def pixel_under_disk(session, radius: float, h: float, parent: str | None) -> float:
    centre = world_points()[ROW, COL]
    light = (
        f"{{type: disk, position: [{centre[0]}, {h}, {centre[2]}], direction: [0, -1, 0], radius: {radius}}}"
        if parent is None
        else f"{{type: disk, parent: rig, position: [0, {h}, 0], direction: [0, -1, 0], radius: {radius}}}"
    )
    text = SCENE.format(lights=light, material=WHITE, model="lambert", shading="")
    if parent is not None:  # a transform-only parent over the pixel, scaled differently on x and z
        rig = f"{{name: rig, mesh: null, translate: [{centre[0]}, 0, {centre[2]}], scale: {parent}}}"
        text = text.replace("objects: [", f"objects: [{rig}, ")
    img = session.render(resolve(scene_from_text(text)))
    return float(img[ROW, COL, 0]) / (ALBEDO_R * RADIANCE_R)


def test_the_equal_area_radius_written_out():
    """sqrt(2 pi / (32 sin(pi / 16))) = sqrt(6.28319 / (32 x 0.19509)) = 1.00323."""
    grow = math.sqrt(2 * math.pi / (EDGES * math.sin(2 * math.pi / EDGES)))
    assert abs(grow - 1.00323) < 1e-5
    # and the on-axis sum, in the far limit, is the small-light limit A / h^2 of that area
    assert on_axis(grow, 1000.0) * 1000.0**2 == pytest.approx(math.pi, rel=1e-5)


# The disk's world radius: r, or under a parent scaled 2.5 and 0.5 along the disk's two axes (x and
# z) the geometric mean of the two, r sqrt(1.25), which keeps the area of the ellipse they make.
CASES = [(0.5, None, 0.5), (0.4, "[2.5, 1, 0.5]", 0.4 * math.sqrt(1.25))]


@pytest.mark.parametrize(("radius", "parent", "world_radius"), CASES)
@pytest.mark.parametrize("h", [0.3, 1.0, 3.0])
def test_the_disk_polygon_has_the_disk_area(session, radius, parent, world_radius, h):
    measured = pixel_under_disk(session, radius, h, parent)
    grow = math.sqrt(2 * math.pi / (EDGES * math.sin(2 * math.pi / EDGES)))
    expected = on_axis(world_radius * grow, h)
    inscribed = on_axis(world_radius, h)
    # Measured on llvmpipe: 6e-6 (h = 0.3) to 2.0e-5 (h = 3) of the value below the equal-area
    # polygon's (float32 shading); tolerance 3x the largest. The inscribed polygon's value is 0.17%
    # (h = 0.3) to 0.63% (h = 3) lower: 28x the tolerance at the least.
    assert measured == pytest.approx(expected, rel=6e-5)
    assert abs(measured - inscribed) > 20 * 6e-5 * expected
    R = circumradius(measured, h)
    area = 0.5 * EDGES * R * R * math.sin(2 * math.pi / EDGES)
    # The vertices' area read back is the disk's: measured 2.4e-5 of it at most, tolerance 3x (the
    # inscribed polygon's is 0.64% short).
    assert area == pytest.approx(math.pi * world_radius**2, rel=7e-5)
