"""The fitted clip planes' promise (lighthouse/scene/framing.py fit_planes): far at twice the
farthest vertex in front of the eye, near at half the nearest visible surface, but never closer than
far / 1e5 (framing.MAX_DEPTH_RATIO), so that fitted planes never ask more of a 24-bit depth buffer
than far / near = 1e5 (resolve.py warns past it only for planes the scene sets). Each scene here
has planes worked out by hand: where the bound binds, near is far / 1e5 exactly; where it does
not, near is the nearest surface's half.
"""

from __future__ import annotations

import math

import pytest

from lighthouse.scene import resolve, scene_from_text

BOUND = 1e5


def planes(text: str) -> tuple[float, float]:
    scene = resolve(scene_from_text(text + "\nrender: {size: [64, 64]}\n"))
    assert not scene.warnings
    return scene.view.near, scene.view.far


def floor_at(eye_height: float) -> str:
    """Looking level (fov 40) over a floor 20 x 20 whose far corners are 10 ahead of the eye."""
    return (
        f"camera: {{position: [0, {eye_height}, 0], target: [0, {eye_height}, -1], fov: 40}}\n"
        "objects: [{mesh: plane, scale: 10}]"
    )


def test_an_eye_a_hair_above_the_floor_gets_near_at_far_over_1e5():
    """Eye 1e-4 above the floor: far = 2 x 10 = 20. The floor's nearest visible point is on the
    frustum's bottom edge, at depth 1e-4 / tan 20 deg = 2.747e-4, whose half (1.374e-4) is nearer
    than 20 / 1e5 = 2e-4: the bound decides."""
    near, far = planes(floor_at(1e-4))
    assert far == pytest.approx(20.0, rel=1e-12)
    assert 0.5 * 1e-4 / math.tan(math.radians(20)) < 2e-4
    assert near == pytest.approx(2e-4, rel=1e-12)
    assert far / near <= BOUND * (1 + 1e-12)


def test_an_eye_higher_above_the_floor_keeps_the_nearest_surface_half():
    """Eye 1e-3 above it: near = 0.5 x 1e-3 / tan 20 deg = 1.3737e-3, past 2e-4: the ratio is
    20 / 1.3737e-3 = 14559, under the bound, and the bound plays no part."""
    near, far = planes(floor_at(1e-3))
    assert far == pytest.approx(20.0, rel=1e-12)
    assert near == pytest.approx(0.5 * 1e-3 / math.tan(math.radians(20)), rel=1e-9)
    assert far / near == pytest.approx(14559, rel=1e-4)


def test_an_eye_on_the_floor_sees_depth_zero_and_gets_the_bound():
    """Eye in the floor's plane: the floor is seen down to depth 0 (clipped to the frustum it
    reaches the eye), so only the bound keeps near off 0: 20 / 1e5."""
    near, far = planes(floor_at(0.0))
    assert (near, far) == pytest.approx((2e-4, 20.0), rel=1e-12)


def test_a_tiny_near_part_and_a_far_one_are_held_to_the_bound():
    """A cube of half-size 0.01 centred 0.05 ahead (nearest vertex at depth 0.04) and a unit cube
    5000 ahead (farthest vertex at 5001): far = 10002; half the nearest, 0.02, would be a ratio of
    500 100, so near = 10002 / 1e5 = 0.10002 (the tiny cube is clipped: what the bound costs)."""
    near, far = planes(
        "camera: {position: [0, 0, 0], target: [0, 0, -1], fov: 45}\n"
        "objects: [{mesh: cube, scale: 0.01, translate: [0, 0, -0.05]}, {mesh: cube, translate: [0, 0, -5000]}]"
    )
    assert far == pytest.approx(10002.0, rel=1e-12)
    assert near == pytest.approx(0.10002, rel=1e-12)
    assert far / near <= BOUND * (1 + 1e-12)


def test_an_orthographic_eye_inside_a_box_gets_the_bound():
    """Orthographic, the eye at the centre of a cube of half-size 5 looking along -z, the view 20
    high (and wide): the farthest vertices are at depth 5 (far 10) and its side faces, at x, y =
    +-5 within the view's +-10, reach depth 0: near = 10 / 1e5. With a view 2 high only the back
    face (depth 5) is seen, and near is its half, 2.5."""
    text = (
        "camera: {position: [0, 0, 0], target: [0, 0, -1], projection: orthographic, height: HEIGHT}\n"
        "objects: [{mesh: cube, scale: 5}]"
    )
    assert planes(text.replace("HEIGHT", "20")) == pytest.approx((1e-4, 10.0), rel=1e-12)
    assert planes(text.replace("HEIGHT", "2")) == pytest.approx((2.5, 10.0), rel=1e-12)
