"""The framed camera and ``detail: auto``'s choice, worked out here: the camera from the bounds by
the documented formula, the silhouette it gives in pixels by trigonometry, and auto's detail
read from the shipped table (data, not code) with the rule's constants written out."""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pytest

from lighthouse.scene import resolve, scene_from_text

TABLE = Path(__file__).resolve().parents[2] / "lighthouse" / "data" / "detail_table.json"


def test_framed_camera_leaves_the_vertices_a_ten_percent_margin():
    """A vertex at (x, y, z) from the target projects to x / (d - z) / tan(fov/2) (square image):
    within 0.9 when d >= z + |x| / (0.9 tan(fov/2)). Two cubes (half-size 1) at x = 0 and x = 4:
    target (2, 0, 0), the extreme corners at x = +-3, z = 1, so d = 1 + 3 / (0.9 tan 25 deg)."""
    scene = resolve(scene_from_text("camera: {fov: 50}\nobjects: [{mesh: cube}, {mesh: cube, translate: [4, 0, 0]}]"))
    d = 1 + 3 / (0.9 * math.tan(math.radians(25)))
    np.testing.assert_allclose(scene.view.target, [2, 0, 0], atol=1e-9)
    np.testing.assert_allclose(scene.view.position, [2, 0, d], atol=1e-6)


def test_a_wide_image_frames_by_its_width_and_a_tall_one_by_its_height():
    """tan of the horizontal half-angle is aspect * tan(fov/2): a 2:1 image fits the row of cubes
    (x extent 3) by height (y extent 1) only if 3 / 2 < 1 fails: width decides, d = 1 + 3 / (0.9 * 2 t)."""
    text = "camera: {{fov: 50}}\nobjects: [{{mesh: cube}}, {{mesh: cube, translate: [4, 0, 0]}}]\nrender: {{size: [{w}, {h}]}}"
    t = math.tan(math.radians(25))
    wide = resolve(scene_from_text(text.format(w=200, h=100)))
    assert wide.view.position[2] == pytest.approx(1 + 3 / (0.9 * 2 * t))
    square_rows = resolve(scene_from_text(text.format(w=400, h=100)))  # 4:1: x needs 3 / 4 < 1, height decides
    assert square_rows.view.position[2] == pytest.approx(1 + 1 / (0.9 * t))


def test_framed_sphere_silhouette_fills_ninety_percent_of_the_frame(session):
    """For a sphere the vertex rule is its tangent cone: the silhouette's radius is 0.9 of the
    half-height in pixels (0.9 * 64 = 57.6 here), centred."""
    h = 128
    session.render(
        resolve(scene_from_text(f"camera: {{fov: 40}}\nobjects: [{{mesh: sphere, detail: 96}}]\nrender: {{size: [{h}, {h}]}}"))
    )
    covered = session.frame.coverage > 0
    assert abs(math.sqrt(covered.sum() / math.pi) - 0.9 * h / 2) < 0.5
    rows, cols = np.nonzero(covered)
    assert abs(rows.mean() - (h - 1) / 2) < 0.25 and abs(cols.mean() - (h - 1) / 2) < 0.25


def test_framed_orthographic_height_gives_the_bounds_ninety_percent_of_the_shorter_side(session):
    """height = 2 max(|y|, |x| / aspect) / 0.9: a unit sphere's radius is 0.9 of half the image's
    height when the image is wide, and of half its width when it is tall."""
    for w, h in ((160, 96), (96, 160)):
        img = session.render(
            resolve(
                scene_from_text(
                    f"camera: {{projection: orthographic}}\nobjects: [{{mesh: sphere, detail: 96}}]\nrender: {{size: [{w}, {h}]}}"
                )
            )
        )
        assert img.shape[:2] == (h, w)
        radius_px = math.sqrt((session.frame.coverage > 0).sum() / math.pi)
        assert abs(radius_px - min(w, h) / 2 * 0.9) < 0.5, (w, h, radius_px)


AUTO = """
camera: {{position: [0, 0, 5], projection: orthographic, height: {height}}}
lights: [{{type: point, position: [2, 2, 3]}}]
objects: [{{mesh: {mesh}, detail: auto, auto_tolerance: {tol}, material: {{ks: {ks}, shininess: {shininess}}}}}]
shading: {{model: {model}, precision: {precision}}}
render: {{size: [{size}, {size}]}}
"""
MARGIN, SILHOUETTE = 0.6, 0.5  # auto aims under 60% of the tolerance, the outline within half a pixel
CASES = [  # mesh, model, precision, ks, shininess, tolerance, ortho height, size
    ("icosphere", "blinn-phong", "fragment", 0.5, 32, 1.0, 4, 256),
    ("icosphere", "blinn-phong", "fragment", 0.5, 32, 0.4, 4, 256),
    ("icosphere", "phong", "vertex", 0.5, 32, 1.0, 8, 128),
    ("icosphere", "lambert", "vertex", 0.5, 32, 2.0, 20, 64),
    ("icosphere", "blinn-phong", "vertex", 0.0, 32, 1.0, 4, 512),
    ("sphere", "blinn-phong", "fragment", 0.5, 8, 1.0, 4, 256),
    ("sphere", "phong", "vertex", 0.5, 100, 0.5, 10, 256),
    ("sphere", "lambert", "face", 0.5, 32, 3.0, 6, 128),
]


def by_hand(table, mesh, model, precision, ks, shininess, tol, height, size, margin=MARGIN):
    radius = 1 / (height / 2) * size / 2  # orthographic: pixels per world unit times the radius
    exponent = 0 if ks == 0 or model == "lambert" else shininess * (4 if model == "blinn-phong" else 1)
    e = next(b for b in (0, 32, 128, 512) if b >= exponent)
    r = next((b for b in (16, 64, 256) if b >= radius), 256)
    errors = table["entries"][mesh][precision][str(e)][str(r)]
    for d in sorted(errors, key=int):
        if errors[d] <= margin * tol and table["sagitta"][mesh][d] * radius <= SILHOUETTE:
            return int(d)
    return max(int(d) for d in errors)


@pytest.mark.parametrize("case", CASES, ids=lambda c: "-".join(map(str, c[:3])) + f"-tol{c[5]}-{c[7]}px")
def test_auto_picks_the_detail_worked_out_from_the_table(case):
    mesh, model, precision, ks, shininess, tol, height, size = case
    text = AUTO.format(
        mesh=mesh, model=model, precision=precision, ks=ks, shininess=shininess, tol=tol, height=height, size=size
    )
    node = resolve(scene_from_text(text)).nodes[0]
    assert node.auto is not None and node.auto.detail == by_hand(json.loads(TABLE.read_text()), *case)
    assert node.auto.radius_px == pytest.approx(size / height)


def test_the_cases_above_would_see_a_different_margin():
    """The rule's margin decides some of the cases: a test of the choice is also a test of it."""
    table = json.loads(TABLE.read_text())
    assert any(by_hand(table, *c) != by_hand(table, *c, margin=1.0) for c in CASES)
    assert any(by_hand(table, *c) != by_hand(table, *c, margin=0.3) for c in CASES)
