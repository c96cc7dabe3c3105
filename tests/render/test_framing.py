"""The default camera fits any scale: framed with a 10% margin, clip planes fitted to the depth
range, and an image showing nothing is a warning that says why (render --strict: an error)."""

from __future__ import annotations

import math
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from lighthouse.scene import resolve, scene_from_text

ROOT = Path(__file__).parents[2]
SIZE = 96


def sphere_scene(scale: float, translate=(0, 0, 0), camera: str = "{}") -> str:
    return (
        f"camera: {camera}\nobjects: [{{mesh: sphere, detail: 48, scale: {scale}, translate: {list(translate)}}}]\n"
        f"render: {{size: [{SIZE}, {SIZE}]}}"
    )


def test_a_unit_scene_uses_the_fitted_planes_documented(session):
    """Unit sphere, fov 45: the eye at d, nearest vertex at depth d - 1, farthest d + 1; near is
    half the first, far twice the second."""
    scene = resolve(scene_from_text(sphere_scene(1)))
    d = float(scene.view.position[2])
    assert scene.view.near == pytest.approx((d - 1) / 2, rel=1e-6)
    assert scene.view.far == pytest.approx(2 * (d + 1), rel=1e-6)


@pytest.mark.parametrize("scale", [1e-4, 0.04, 305.0, 1e6])
def test_the_same_sphere_at_any_scale_renders_the_same_image(session, scale):
    """The framed camera, its planes and the default light all scale with the scene: the image of a
    sphere 1e-4 or 1e6 across is the unit sphere's, to 0.05 of a step (fixed 0.1/100 planes clipped both)."""
    unit = session.render(resolve(scene_from_text(sphere_scene(1))))
    scaled_scene = resolve(scene_from_text(sphere_scene(scale, translate=(3 * scale, -scale, 0))))
    assert not scaled_scene.warnings
    scaled = session.render(scaled_scene)
    assert session.frame.covered
    assert np.abs(scaled - unit).max() < 0.05 / 255, np.abs(scaled - unit).max()  # measured 0.004 steps


def test_the_bounds_fill_at_most_ninety_percent_of_a_wide_frame(session):
    """A CAD-like box 305 x 170 x 40 units, off the origin: its covered pixels' extent is at most
    90% of the frame on both axes, and exactly 90% on one of them (the fit is tight), to a pixel."""
    text = (
        "objects: [{mesh: cube, scale: [152.5, 85, 20], translate: [1000, -40, 7], rotate: [0, 0, 0]}]\n"
        "render: {size: [160, 90]}"
    )
    session.render(resolve(scene_from_text(text)))  # the test session keeps coverage
    covered = session.frame.coverage > 0
    rows, cols = np.nonzero(covered)
    span = ((cols.max() - cols.min() + 1) / 160, (rows.max() - rows.min() + 1) / 90)
    assert max(span) <= 0.9 + 1 / 90 and max(span) >= 0.9 - 2 / 90, span
    assert abs((cols.max() + cols.min()) / 2 - 79.5) <= 1 and abs((rows.max() + rows.min()) / 2 - 44.5) <= 1


def test_a_floor_under_the_camera_sets_near_by_its_nearest_visible_point():
    """Eye 0.25 above a floor, looking level with fov 40: the floor's nearest visible point is on
    the bottom edge of the frustum, at depth 0.25 / tan(20 deg); near is half of that (none of the
    floor's vertices is in front of the eye at that depth: they are 20 units away or behind)."""
    text = (
        "camera: {position: [0, 0.25, 0], target: [0, 0.25, -1], fov: 40}\n"
        "objects: [{mesh: plane, scale: 20}]\nrender: {size: [64, 64]}"
    )
    scene = resolve(scene_from_text(text))
    assert scene.view.near == pytest.approx(0.5 * 0.25 / math.tan(math.radians(20)), rel=1e-6)


def test_a_plane_the_scene_sets_is_kept_and_the_other_fitted_past_it():
    both = resolve(scene_from_text(sphere_scene(1, camera="{near: 0.5, far: 50}")))
    assert (both.view.near, both.view.far) == (0.5, 50)
    near_only = resolve(scene_from_text(sphere_scene(1, camera="{near: 0.01}")))
    fitted = resolve(scene_from_text(sphere_scene(1)))
    assert near_only.view.near == 0.01 and near_only.view.far == pytest.approx(fitted.view.far)
    far_only = resolve(scene_from_text(sphere_scene(1, camera="{far: 1000}")))
    assert far_only.view.far == 1000 and far_only.view.near == pytest.approx(fitted.view.near)


@pytest.mark.parametrize(
    ("camera", "why"),
    [
        ("{position: [0, 0, 5], target: [0, 0, 10]}", "every object is behind the camera"),
        ("{position: [0, 0, 10], target: [0, 0, 0], far: 5}", "beyond the far plane"),
        ("{position: [0, 0, 10], target: [0, 0, 0], near: 20}", "nearer than the near plane"),
        # Looking along +X with up +Y: right is +Z, and the sphere (at z = -10) is to the left.
        ("{position: [0, 0, 10], target: [30, 0, 10], up: [0, 1, 0]}", "outside the view, to its left"),
        ("{position: [0, 0, 10], target: [30, 0, 10], up: [0, 0, 1]}", "outside the view, below it"),
    ],
)
def test_an_image_showing_nothing_says_why(session, camera, why):
    scene = resolve(scene_from_text(sphere_scene(1, camera=camera)))
    session.render(scene)
    assert session.frame.covered is False
    assert why in session.nothing_visible(scene)


def test_a_visible_object_is_no_warning(session):
    scene = resolve(scene_from_text(sphere_scene(1)))
    session.render(scene)
    assert session.frame.covered is True and session.nothing_visible(scene) is None


def _cli(*args, cwd):
    return subprocess.run(
        [sys.executable, "-m", "lighthouse", *args], capture_output=True, text=True, cwd=cwd, timeout=120
    )


def test_render_warns_on_an_empty_image_and_strict_fails_it_writing_nothing(tmp_path):
    (tmp_path / "empty.yaml").write_text(sphere_scene(1, camera="{position: [0, 0, 5], target: [0, 0, 10]}"))
    (tmp_path / "fine.yaml").write_text(sphere_scene(1))
    loose = _cli("render", "empty.yaml", "fine.yaml", "-o", "loose/", cwd=tmp_path)
    assert loose.returncode == 0, loose.stderr
    assert (
        loose.stderr.strip() == "warning: empty.yaml: nothing is visible: every object is behind the camera"
    )
    assert (tmp_path / "loose" / "empty.png").exists()
    strict = _cli("render", "empty.yaml", "fine.yaml", "-o", "strict/", "--strict", cwd=tmp_path)
    assert strict.returncode == 1
    assert strict.stderr.strip() == "error: empty.yaml: nothing is visible: every object is behind the camera"
    assert not (tmp_path / "strict" / "empty.png").exists() and (tmp_path / "strict" / "fine.png").exists()


def test_explain_states_the_planes_and_whether_they_were_fitted(tmp_path):
    (tmp_path / "s.yaml").write_text(sphere_scene(1, camera="{far: 40}"))
    r = _cli("render", "s.yaml", "--explain", "-o", "s.png", cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    camera = next(line for line in r.stdout.splitlines() if line.strip().startswith("camera:"))
    near = float(camera.split("near ")[1].split()[0])
    assert "(fitted: half the nearest visible depth)" in camera and "far 40," not in camera
    assert camera.rstrip().endswith("far 40") and near == pytest.approx(
        resolve(scene_from_text(sphere_scene(1))).view.near, rel=1e-3
    )
