"""Rotations in the documented order (X, then Y, then Z), scales and translations through a parent
chain (forward kinematics), checked against matrices written out here: where markers land in
the image, which way a tilted plane faces, where a parented light shines from."""

from __future__ import annotations

import numpy as np
import pytest

from lighthouse.scene import resolve, scene_from_text
from tests.handderived.floor import HEIGHT, SIZE, point_light, render_floor, world_points
from tests.handderived.hand import local


def test_rotation_order_on_one_vector():
    """rotate [90, 90, 0] takes +Y to +Z (X first) and then to +X (Y second); the other order
    would leave it at +Z. rotate [0, 90, 90] takes +X to -Z (Y first) and leaves it there (Z);
    Z first would give +Y. Worked out on paper, then through the library."""
    from lighthouse import maths

    np.testing.assert_allclose(maths.rotation_xyz([90, 90, 0])[:3, :3] @ [0, 1, 0], [1, 0, 0], atol=1e-12)
    np.testing.assert_allclose(maths.rotation_xyz([0, 90, 90])[:3, :3] @ [1, 0, 0], [0, 0, -1], atol=1e-12)
    np.testing.assert_allclose(
        maths.local_matrix([1, 2, 3], [35, 50, 20], [2, 0.5, 1.5]),
        local([1, 2, 3], [35, 50, 20], [2, 0.5, 1.5]),
        atol=1e-12,
    )


# A transform-only chain: base -> arm -> markers. Each marker is a small unlit sphere of its own
# colour (ka = 1, kd = ks = 0: the colour exactly), seen from above through the floor camera.
BASE = ((0.3, 0.0, 0.2), (0, 30, 0), (1.5, 1.0, 1.2))
ARM = ((0.6, 0.1, -0.3), (35, 50, 20), (1.0, 0.8, 1.0))
MARKERS = [  # (parent, translate, colour)
    ("base", (0.0, 0.0, 0.0), (1, 0, 0)),
    ("base", (0.8, 0.0, 0.5), (0, 1, 0)),
    ("arm", (0.0, 0.0, 0.0), (0, 0, 1)),
    ("arm", (0.7, 0.0, 0.0), (1, 1, 0)),
    ("arm", (0.0, 0.6, -0.5), (0, 1, 1)),
]
CHAIN = f"""
camera: {{position: [0, 4, 0], target: [0, 0, 0], up: [0, 0, -1], projection: orthographic, height: {HEIGHT}}}
lights: [{{type: directional, direction: [0, -1, 0]}}]
shading: {{model: phong}}
render: {{size: [{SIZE[0] * 4}, {SIZE[1] * 4}], background: [0, 0, 0, 0]}}
objects:
  - {{name: base, mesh: null, translate: {list(BASE[0])}, rotate: {list(BASE[1])}, scale: {list(BASE[2])}}}
  - {{name: arm, parent: base, mesh: null, translate: {list(ARM[0])}, rotate: {list(ARM[1])}, scale: {list(ARM[2])}}}
""" + "".join(
    f"  - {{parent: {p}, mesh: sphere, detail: 24, translate: {list(tr)}, scale: 0.1, "
    f"material: {{color: {list(c)}, ka: 1, kd: 0, ks: 0}}}}\n"
    for p, tr, c in MARKERS
)


def to_pixel(p: np.ndarray, w: int, h: int) -> tuple[float, float]:
    """(column, row) of a world point's image under the floor camera (right +X, top -Z)."""
    half_h = HEIGHT / 2
    return (p[0] / (half_h * w / h) + 1) / 2 * w - 0.5, (1 + p[2] / half_h) / 2 * h - 0.5


def test_markers_land_where_the_written_out_chain_puts_them(session):
    img = session.render(resolve(scene_from_text(CHAIN)))
    h, w = img.shape[:2]
    m_base = local(*BASE)
    m_arm = m_base @ local(*ARM)
    for parent, tr, colour in MARKERS:
        centre = ({"base": m_base, "arm": m_arm}[parent] @ np.append(tr, 1.0))[:3]
        mine = np.all(np.abs(img[..., :3] - colour) < 1e-3, axis=-1) & (img[..., 3] > 0)
        assert mine.sum() > 30, f"marker {colour} not found"
        rows, cols = np.nonzero(mine)
        col, row = to_pixel(centre, w, h)
        # An ellipse's centroid is its centre's image; a few pixels are hidden behind other markers at most.
        assert abs(cols.mean() - col) < 0.5 and abs(rows.mean() - row) < 0.5, (colour, cols.mean(), rows.mean(), col, row)


@pytest.mark.parametrize("rotate", [(25, 60, 35), (-30, 45, 10), (40, 0, -25)])
def test_a_tilted_plane_faces_where_its_rotations_turn_plus_y(session, rotate):
    """Lambert under a directional light is N.L on the whole plane; N is +Y turned by the
    written-out chain, through the inverse transpose (the parent scales unevenly)."""
    text = f"""
camera: {{position: [0, 4, 0], target: [0, 0, 0], up: [0, 0, -1], projection: orthographic, height: 4}}
lights: [{{type: directional, direction: [0.3, -1, 0.4]}}]
shading: {{model: lambert}}
render: {{size: [64, 48], background: [0, 0, 0, 0]}}
objects:
  - {{name: p, mesh: null, rotate: [10, -20, 15], scale: [1.3, 0.7, 1.0]}}
  - {{parent: p, mesh: plane, detail: 1, scale: 0.8, rotate: {list(rotate)}, material: {{color: [1, 1, 1]}}}}
"""
    img = session.render(resolve(scene_from_text(text)))
    m = local((0, 0, 0), (10, -20, 15), (1.3, 0.7, 1.0)) @ local((0, 0, 0), rotate, (0.8, 0.8, 0.8))
    n = np.linalg.inv(m[:3, :3]).T @ [0, 1, 0]
    n /= np.linalg.norm(n)
    n = n if n[1] > 0 else -n  # two-sided: the side the camera sees
    L = -np.array([0.3, -1, 0.4]) / np.linalg.norm([0.3, -1, 0.4])
    lit = img[..., 3] > 0
    assert lit.sum() > 150
    np.testing.assert_allclose(img[..., 0][lit], max(float(n @ L), 0.0), atol=1e-4)


def test_a_parented_light_shines_from_its_written_out_world_position(session):
    """A point light at [0, 0.5, 0] under a rotated, scaled, moved parent: its world position is
    the parent's matrix times it, and the floor shows exactly that light."""
    text = """
camera: {position: [0, 4, 0], target: [0, 0, 0], up: [0, 0, -1], projection: orthographic, height: 4}
lights: [{type: point, parent: holder, position: [0.4, 0.5, 0]}]
shading: {model: lambert}
render: {size: [64, 48], background: [0, 0, 0, 0]}
objects:
  - {name: holder, mesh: null, translate: [0.5, 0.3, -0.2], rotate: [20, 40, -30], scale: 1.4}
  - {mesh: plane, detail: 1, scale: 4, material: {color: [1, 1, 1]}}
"""
    img = session.render(resolve(scene_from_text(text)))[..., 0]
    pos = (local((0.5, 0.3, -0.2), (20, 40, -30), (1.4, 1.4, 1.4)) @ [0.4, 0.5, 0, 1])[:3]
    assert pos[1] > 0.2
    L, _ = point_light(pos, world_points())
    np.testing.assert_allclose(img, np.maximum(L[..., 1], 0), rtol=2e-4, atol=2e-5)


def test_render_floor_helper_matches_an_unrotated_light(session):
    """The floor camera itself, by hand: a point light over (1, 0, -0.5) is brightest at the pixel
    over (1, 0, -0.5), right of centre and above it."""
    img = render_floor(session, "{type: point, position: [1, 0.3, -0.5]}", "{color: [1, 1, 1]}", "lambert")
    row, col = np.unravel_index(np.argmax(img[..., 0]), img.shape[:2])
    c, r = to_pixel(np.array([1, 0, -0.5]), SIZE[0], SIZE[1])
    assert abs(col - c) <= 0.5 and abs(row - r) <= 0.5


def test_many_local_matrices_at_once_are_the_hand_written_product():
    """maths.local_matrices (a scene of 100 000 objects builds them in one go) against T Rz Ry Rx S
    written out in hand.py, for random transforms, uniform and per-axis scales."""
    from lighthouse import maths

    rng = np.random.default_rng(7)
    translates = rng.normal(size=(64, 3)) * 10
    rotates = rng.uniform(-400, 400, size=(64, 3))
    scales = np.where(rng.random((64, 1)) < 0.5, rng.uniform(0.1, 4, (64, 1)), rng.uniform(0.1, 4, (64, 3)))
    got = maths.local_matrices(translates, rotates, scales)
    for k in range(64):
        want = local(tuple(translates[k]), tuple(rotates[k]), tuple(np.broadcast_to(scales[k], 3)))
        np.testing.assert_allclose(got[k], want, atol=1e-12)
