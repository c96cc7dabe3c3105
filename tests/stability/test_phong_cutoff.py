"""Phong's specular cut-off against Blinn-Phong under a grazing light.

Phong's (R.V)^a is clamped to 0 wherever R and V are more than 90 degrees apart, even where the
surface is lit and faces the viewer; Blinn-Phong's N.H = (N.L + N.V) / |L + V| is positive wherever
N.L > 0 and N.V > 0, so its highlight covers the whole lit, visible surface. With a light low over
a plane (grazing), Phong's highlight ends in a cliff inside the lit area; Blinn-Phong's does not.
Both are the models as defined (conventions.md), and the renders match the exact reference.

The terminator is another matter: both models cut the specular to 0 where N.L <= 0, so a backlit
sphere shows a step at the terminator in both, of about the same size at blinn_exponent 4.

Specular only (ka = kd = 0, ks = 1, white) so that the image is the specular term.
"""

from __future__ import annotations

import numpy as np
import pytest
from scipy.ndimage import binary_dilation

from lighthouse.exact.scene import reference_image
from lighthouse.metrics import STEP, error_stats
from lighthouse.scene import resolve, scene_from_text

PLANE = """
camera: {{position: [0, 2, 4], target: [0, 0, -1], fov: 50}}
lights: [{{type: point, position: [0, 0.3, -2]}}]
objects: [{{mesh: plane, detail: 1, scale: 4, material: {{color: [1, 1, 1], ka: 0, kd: 0, ks: 1, shininess: 1}}}}]
shading: {{model: {model}, precision: fragment, blinn_exponent: 1}}
render: {{size: [128, 128], background: [0, 0, 0, 0]}}
"""

BACKLIT = """
camera: {{position: [0, 0, 4], target: [0, 0, 0], fov: 40}}
lights: [{{type: point, position: [0, 3, -1.5]}}]
objects: [{{mesh: sphere, detail: 64, material: {{color: [1, 1, 1], ka: 0, kd: 0, ks: 1, shininess: 8}}}}]
shading: {{model: {model}, precision: fragment, blinn_exponent: 4}}
render: {{size: [128, 128], background: [0, 0, 0, 0]}}
"""


def _render(session, text):
    scene = resolve(scene_from_text(text))
    img = session.render(scene)
    assert np.isfinite(img).all()
    return img, reference_image(scene)


@pytest.mark.parametrize("model", ["phong", "blinn-phong"])
def test_grazing_plane_matches_the_reference(session, model):
    # Tolerance 0.1 step RMSE, 1 step max: a plane is exact (constant normal, exact positions);
    # measured 0.00 / 0.0 steps for both models.
    img, ref = _render(session, PLANE.format(model=model))
    stats = error_stats(img, ref.rgba, img[..., 3] > 0, ref.mask)
    assert stats.pixels > 0.4 * img[..., 0].size
    assert stats.rmse_steps < 0.1 and stats.max_steps < 1.0, stats


def test_phong_cuts_the_highlight_off_inside_the_lit_area(session):
    phong, _ = _render(session, PLANE.format(model="phong"))
    blinn, _ = _render(session, PLANE.format(model="blinn-phong"))
    lit = phong[..., 3] > 0  # the light is above the plane: every visible point has N.L > 0
    phong_zero = lit & (phong[..., 0] <= 0.0)
    # Measured: Phong has no specular at all on 16.2% of the lit plane (R.V < 0 beyond the light),
    # Blinn-Phong on none of it (its smallest value is 0.155).
    # README: 16%, asserted to its rounding.
    assert 0.155 < phong_zero[lit].mean() < 0.165, phong_zero[lit].mean()
    assert blinn[..., 0][lit].min() > 0.1, blinn[..., 0][lit].min()
    # And Phong's highlight ends in a cliff: a pixel beside the cut has 0.241 (61 steps) for
    # shininess 1, against exactly 0 next to it (README: a 61-step cliff; measured 61.4).
    edge = lit & ~phong_zero & binary_dilation(phong_zero)
    assert 60 * STEP < phong[..., 0][edge].max() < 62.5 * STEP, phong[..., 0][edge].max() / STEP


@pytest.mark.parametrize(("model", "measured"), [("phong", 0.2704), ("blinn-phong", 0.2631)])
def test_both_models_step_at_a_backlit_terminator(session, model, measured):
    """Just inside the terminator (0 < exact N.L < 0.03) the specular is 0.27 (Phong) and 0.26
    (Blinn-Phong, b = 4) of the light; just outside it is exactly 0 (no specular where N.L <= 0).
    Tolerance: within 0.02 of the measured step, and the band within 1.5 steps of the reference
    (the tessellated terminator moves by the facet's sagitta, ~3e-4 at detail 64)."""
    img, ref = _render(session, BACKLIT.format(model=model))
    P, N = ref.position, ref.normal
    L = np.array([0.0, 3.0, -1.5]) - P
    L /= np.linalg.norm(L, axis=-1, keepdims=True)
    nl = np.where(ref.mask, np.sum(N * L, axis=-1), np.nan)
    covered = (img[..., 3] > 0) & ref.mask
    band = covered & (nl > 0) & (nl < 0.03)
    dark = covered & (nl < -0.03)
    assert band.sum() >= 30 and dark.sum() > 1000
    step = float(img[..., 0][band].max())
    assert abs(step - measured) < 0.02, step
    assert img[..., :3][dark].max() == 0.0  # the unlit side: exactly nothing
    assert np.abs(img[..., 0][band] - ref.rgba[..., 0][band]).max() < 1.5 * STEP
