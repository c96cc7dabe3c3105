"""Depth precision: camera.near 1e-4 with far 1e4 makes surfaces 0.01 apart fight.

A 24-bit depth buffer resolves about z^2 / (near 2^24) world units at eye distance z: at z = 10
with near = 1e-4 that is 0.06, six times the gap between two concentric spheres of radius 1 and
1.01. Whichever is drawn first wins the ties (GL_LESS), so the inner sphere is drawn first here:
every pixel where the buffer cannot tell the two apart shows the wrong (inner, blue) surface.
Wrong pixels are counted against the reference's nearest-surface index ``ref.object_index``.

Measured on llvmpipe (128x128, z = 10, fov 15, detail 48), fraction of wrong pixels:

    near / far      | resolution at the target (warning) | wrong
    1e-4 / 1e4      | 0.06                               | 66.0%
    1e-3 / 1e3      | 0.006                              |  0.81%
    0.1 / 100       | (no warning)                       |  0.00%

The guard is the warning (for far / near > 1e5), which states the resolution at the target.
"""

from __future__ import annotations

import re

import numpy as np
import pytest

from lighthouse.errors import SceneError
from lighthouse.exact.scene import reference_image
from lighthouse.scene import resolve, scene_from_text
from tests.helpers import covered

SCENE = """
camera: {{position: [0, 0, 10], target: [0, 0, 0], fov: 15, near: {near}, far: {far}}}
lights: [{{type: directional, direction: [-0.3, -0.4, -1]}}]
objects:
  - {{name: inner, mesh: sphere, detail: 48, material: {{color: [0, 0, 1]}}}}
  - {{name: outer, mesh: sphere, detail: 48, scale: 1.01, material: {{color: [1, 0, 0]}}}}
shading: {{model: lambert}}
render: {{size: [128, 128], background: [0, 0, 0, 0]}}
"""


def _wrong_fraction(session, near: str, far: str):
    scene = resolve(scene_from_text(SCENE.format(near=near, far=far)))
    img = session.render(scene)
    assert np.isfinite(img).all()
    ref = reference_image(scene)
    gl_index = np.where(img[..., 0] > img[..., 2], 1, 0)  # red: outer (1), blue: inner (0)
    lit = img[..., :3].max(axis=-1) > 1e-3  # colour tells the objects apart only where lit
    mask = covered(img, ref.mask, erode=2) & lit
    assert mask.sum() > 5000  # the sphere fills much of the frame
    assert set(np.unique(ref.object_index[mask])) == {1}  # exactly, the outer sphere hides the inner
    return float((gl_index != ref.object_index)[mask].mean()), scene.warnings


@pytest.fixture(scope="module")
def measured(session):
    # Written as a user writes them (see test_scientific_notation_is_a_number below).
    return {nf: _wrong_fraction(session, *nf) for nf in (("1e-4", "1e4"), ("1e-3", "1e3"), ("0.1", "100"))}


def test_an_extreme_near_far_ratio_makes_close_surfaces_fight(measured):
    wrong, _ = measured[("1e-4", "1e4")]
    # Measured 66.0%: most of the sphere shows the hidden surface (README: 66%).
    assert 0.64 < wrong < 0.68, wrong


def test_the_warning_states_the_resolution_that_explains_it(measured):
    _, warnings = measured[("1e-4", "1e4")]
    assert len(warnings) == 1, warnings
    w = warnings[0]
    assert w.startswith("<scene>:2:") and "camera.far / camera.near = 1e+08" in w, w
    resolution = float(re.search(r"resolves about ([0-9.e+-]+) world units", w).group(1))
    # z^2 / (near 2^24) at z = 10: 0.0596, printed as 0.06; and it is larger than the 0.01 gap.
    assert resolution == pytest.approx(100 / (1e-4 * 2**24), rel=0.05)
    assert resolution > 0.01


def test_a_resolution_finer_than_the_gap_almost_stops_the_fight(measured):
    wrong, warnings = measured[("1e-3", "1e3")]
    # Still warned (ratio 1e6), resolution 0.006 < 0.01: measured 0.81% wrong, at grazing angles
    # (README: 0.8%).
    assert len(warnings) == 1 and "0.006" in warnings[0], warnings
    assert 0.006 < wrong < 0.01, wrong


def test_a_sane_near_far_has_no_wrong_pixels_and_no_warning(measured):
    wrong, warnings = measured[("0.1", "100")]
    assert warnings == ()
    assert wrong == 0.0, wrong  # measured 0 (README: 0%)


@pytest.mark.parametrize(
    ("text", "value"),
    [("1e-4", 1e-4), ("1E4", 1e4), ("+1e4", 1e4), ("1.0e5", 1e5), ("1.5e-3", 1.5e-3), ("1e+4", 1e4)],
)
def test_scientific_notation_is_a_number(text, value):
    """The scene of this failure mode as a user writes it. PyYAML resolves plain scalars by YAML
    1.1, where 1e-4 (no dot) and 1.0e5 (no exponent sign) are strings; measured in this session
    before lighthouse/scene/source.py added a YAML 1.2 float resolver: SceneError
    "<scene>:2:66: camera.near: expected a number, got '1e-4'". Now the number."""
    scene = scene_from_text(SCENE.format(near=text, far="1e9"))
    assert scene.scene.camera.near == value
    with pytest.raises(SceneError, match=r"camera\.near: expected a number > 0"):
        scene_from_text(SCENE.format(near="-" + text.lstrip("+"), far="1e9"))
