"""Very high shininess (1e4, 1e6) and zero shininess: finite everywhere, and equal to the reference.

Guards: ``safe_pow`` clamps the base to [0, 1] and returns 1 for an exponent <= 0 (GLSL leaves
pow(0, 0) undefined), and the specular is skipped where N.L <= 0.

The high exponents are measured on a plane seen through a narrow lens (fov 8) under a directional
light: the normal is exact and R.V varies slowly across the image, so even (R.V)^1e4 makes a
highlight many pixels wide (on a sphere it would be narrower than a pixel and prove nothing).
Measured (96x96, 8-bit steps, RMSE / max against the reference):

    shininess | phong              | blinn-phong (x4)
    0         | 0.00 / 0.0         | 0.00 / 0.0
    1e4       | 0.01 / 0.2 (1160 px highlight) | 0.03 / 0.45 (822 px)
    1e6       | 0.10 / 4.8         | 0.18 / 8.3

At 1e6 float32 is the limit: R.V carries a relative error of ~6e-8, so x^a is off by ~a * 6e-8
relative (6% at a = 1e6, 24% at Blinn-Phong's 4e6) in the few pixels of the highlight.
"""

from __future__ import annotations

import numpy as np
import pytest

from lighthouse.exact.scene import reference_image
from lighthouse.metrics import STEP, error_stats
from lighthouse.scene import resolve, scene_from_text
from tests.helpers import covered

PLANE = """
camera: {{position: [0, 3, 3], target: [0, 0, 0], fov: 8}}
lights: [{{type: directional, direction: [0, -1, 1]}}]
objects: [{{mesh: plane, material: {{color: [0.8, 0.3, 0.2], ka: 0.1, kd: 0.7, ks: 0.5, shininess: {a:.1f}}}}}]
shading: {{model: {model}, precision: {precision}}}
render: {{size: [96, 96], background: [0, 0, 0, 0]}}
"""

SPHERE = """
camera: {{position: [0, 0, 4], target: [0, 0, 0], fov: 40}}
lights: [{{type: point, position: [2, 2, 3]}}]
objects: [{{mesh: sphere, detail: {detail}, material: {{color: [0.8, 0.3, 0.2], ka: 0.1, kd: 0.7, ks: 0.5, shininess: {a:.1f}}}}}]
shading: {{model: {model}, precision: {precision}}}
render: {{size: [128, 128], background: [0, 0, 0, 0]}}
"""
DIFFUSE_GREEN = 0.1 * 0.3 + 0.7 * 0.3 * np.sqrt(0.5)  # ka g + kd g N.L on the plane (N.L = cos 45)


def _render(session, text):
    scene = resolve(scene_from_text(text))
    img = session.render(scene)
    return img, reference_image(scene)


# (shininess, model) -> allowed (RMSE, max) in steps: about twice to three times what was measured.
BOUNDS = {
    (1e4, "phong"): (0.03, 0.5),
    (1e4, "blinn-phong"): (0.06, 1.0),
    (1e6, "phong"): (0.3, 12.0),
    (1e6, "blinn-phong"): (0.5, 16.0),
}


@pytest.mark.parametrize(("a", "model"), sorted(BOUNDS))
def test_very_high_shininess_matches_the_reference(session, a, model):
    img, ref = _render(session, PLANE.format(a=a, model=model, precision="fragment"))
    assert np.isfinite(img).all()
    stats = error_stats(img, ref.rgba, img[..., 3] > 0, ref.mask)
    rmse, max_steps = BOUNDS[(a, model)]
    assert stats.rmse_steps < rmse and stats.max_steps < max_steps, stats
    # The highlight is really there (and really in the image): green above the diffuse by > 0.01.
    highlight = ((ref.rgba[..., 1] - DIFFUSE_GREEN) > 0.01).sum()
    assert highlight >= (100 if a == 1e4 else 4), highlight
    if (a, model) == (1e4, "phong"):
        assert 1150 <= highlight <= 1170, highlight  # README: a 1160-pixel highlight
    assert img[..., 1].max() > DIFFUSE_GREEN + 0.1
    if a == 1e6:  # float32 is the limit here: the error is real (measured max 4.8 and 8.3 steps)
        assert stats.max_steps > 2.0, stats


@pytest.mark.parametrize("model", ["phong", "blinn-phong"])
def test_zero_shininess_is_a_constant_specular_on_the_lit_side(session, model):
    """x^0 = 1: ks everywhere N.L > 0. On the plane (all lit) that is exact: measured 0.00 steps."""
    img, ref = _render(session, PLANE.format(a=0, model=model, precision="fragment"))
    assert np.isfinite(img).all()
    stats = error_stats(img, ref.rgba, img[..., 3] > 0, ref.mask)
    assert stats.rmse_steps < 0.1 and stats.max_steps < 1.0, stats
    np.testing.assert_allclose(img[..., 1][img[..., 3] > 0], DIFFUSE_GREEN + 0.5, atol=1e-5)


@pytest.mark.parametrize("model", ["phong", "blinn-phong"])
def test_zero_shininess_on_a_sphere_steps_by_ks_at_the_terminator(session, model):
    """On a sphere the specular jumps from ks to 0 at the terminator, which the tessellated sphere
    draws a little elsewhere than the exact one: measured 2 of 6204 pixels (0.03%) off by the
    full ks = 0.5 (127.5 steps), both with |exact N.L| < 2e-4; elsewhere measured max 0.23 steps.
    Tolerances: 0.1% of pixels over a step; 1 step where |N.L| > 0.05."""
    img, ref = _render(session, SPHERE.format(a=0, detail=64, model=model, precision="fragment"))
    assert np.isfinite(img).all()
    stats = error_stats(img, ref.rgba, img[..., 3] > 0, ref.mask)
    assert stats.frac_over_step < 0.001, stats
    L = np.array([2.0, 2.0, 3.0]) - ref.position
    L /= np.linalg.norm(L, axis=-1, keepdims=True)
    nl = np.sum(ref.normal * L, axis=-1)
    away = covered(img, ref.mask) & (np.abs(nl) > 0.05)  # less the 1-px silhouette ring
    assert np.abs(img[..., :3][away] - ref.rgba[..., :3][away]).max() < STEP


@pytest.mark.parametrize("a", [0.0, 1e4, 1e6])
@pytest.mark.parametrize("precision", ["face", "vertex", "fragment"])
@pytest.mark.parametrize("model", ["phong", "blinn-phong"])
def test_every_precision_stays_finite(session, a, precision, model):
    img, _ = _render(session, SPHERE.format(a=a, detail=12, model=model, precision=precision))
    assert np.isfinite(img).all()
    assert img[..., :3].max() > 0.05  # lit, not blanked by a guard
