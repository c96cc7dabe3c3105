"""Normals not renormalised after interpolation (``shading.renormalize: false``, a debug switch).

Interpolating unit vertex normals across a face shortens them (to cos(half the angle between
them) at the middle), so N.L and (N.H)^(b a) come out too small: the image is darker inside every
facet, the highlight most of all (its exponent amplifies the shortening). Renormalising per
fragment is the guard.

Measured on llvmpipe (128x128, Blinn-Phong shininess 32, ks 0.5), RMSE / max in 8-bit steps
against the exact reference:

    sphere detail | renormalised | not renormalised
    8             | 1.98 / 20.0  | 10.52 / 126.2
    16            | 0.49 /  5.9  |  6.19 /  86.6
    32            | 0.12 /  1.5  |  1.95 /  29.5

(Lambert at detail 8: 1.77 / 16.9 against 2.68 / 19.7: diffuse suffers far less.)
"""

from __future__ import annotations

import numpy as np
import pytest

from lighthouse.exact.scene import reference_image
from lighthouse.metrics import difference, error_stats
from lighthouse.scene import resolve, scene_from_text

SCENE = """
camera: {{position: [0, 0, 4], target: [0, 0, 0], fov: 40}}
lights: [{{type: point, position: [2, 2, 3]}}]
objects: [{{mesh: sphere, detail: {detail}, scale: {scale}, material: {{color: [0.8, 0.3, 0.2], ka: 0.1, kd: 0.7, ks: 0.5, shininess: 32}}}}]
shading: {{model: {model}, renormalize: {renormalize}, space: {space}}}
render: {{size: [128, 128], background: [0, 0, 0, 0]}}
"""


def _render(session, detail, renormalize, model="blinn-phong", scale=1, space="world"):
    text = SCENE.format(detail=detail, renormalize=renormalize, model=model, scale=scale, space=space)
    scene = resolve(scene_from_text(text))
    img = session.render(scene)
    assert np.isfinite(img).all()
    ref = reference_image(scene)
    return img, error_stats(img, ref.rgba, img[..., 3] > 0, ref.mask)


@pytest.fixture(scope="module")
def errors(session):
    return {(d, r): _render(session, d, r) for d in (8, 16, 32) for r in ("true", "false")}


def test_skipping_renormalisation_multiplies_the_error_at_low_tessellation(errors):
    on, off = errors[(8, "true")][1], errors[(8, "false")][1]
    # Measured 10.52 against 1.98 steps RMSE (5.3x), max 126 against 20.
    assert off.rmse_steps > 4 * on.rmse_steps, (on, off)
    assert off.max_steps > 80, off


def test_the_shortened_normal_only_ever_darkens(errors):
    """The interpolated normal has the renormalised one's direction and a length <= 1: every term
    (N.L, (N.H)^(b a)) is smaller or equal. Tolerance 1e-5 (float32 rounding of equal values)."""
    on, off = errors[(8, "true")][0], errors[(8, "false")][0]
    covered = on[..., 3] > 0
    delta = off[..., :3][covered] - on[..., :3][covered]
    assert delta.max() < 1e-5, delta.max()
    assert delta.min() < -0.3, delta.min()  # the highlight loses most: measured -0.51


# The table above (and README, "Where methods fail"): RMSE in steps by detail, renormalised or not.
MEASURED_RMSE = {(8, "true"): 1.98, (16, "true"): 0.49, (32, "true"): 0.12}
MEASURED_RMSE |= {(8, "false"): 10.52, (16, "false"): 6.19, (32, "false"): 1.95}


def test_the_errors_are_the_measured_ones(errors):
    """Each RMSE within 5% (and 0.01 step) of the table's: the size of the failure, asserted."""
    for key, expected in MEASURED_RMSE.items():
        got = errors[key][1].rmse_steps
        assert abs(got - expected) <= max(0.05 * expected, 0.01), (key, got, expected)


def test_the_added_error_falls_with_tessellation(errors):
    added = [errors[(d, "false")][1].rmse_steps - errors[(d, "true")][1].rmse_steps for d in (8, 16, 32)]
    # Measured 8.54, 5.70, 1.83 steps: the shortening is 1 - cos(h / 2) ~ h^2 / 8 per facet.
    assert added[0] > added[1] > added[2] > 0.5, added


def test_lambert_suffers_far_less_than_the_highlight(session):
    on = _render(session, 8, "true", model="lambert")[1]
    off = _render(session, 8, "false", model="lambert")[1]
    # Measured 2.68 against 1.77 steps (1.5x), against 5.3x for Blinn-Phong.
    assert 1.2 * on.rmse_steps < off.rmse_steps < 2.5 * on.rmse_steps, (on, off)


def test_without_renormalising_a_uniform_scale_changes_nothing(session):
    """README: for uniform scale the three spaces give the same image, and with renormalize: false
    they must too: the switch is to show what interpolation does, not what the normal matrix does.
    Measured in this session before the fix (glsl/forward.vert passed N on unnormalised): under
    scale 2 world space saw normals of length 1/2 (the inverse transpose of 2 I), RMSE 24.9 steps
    against the reference and 158 steps from object space. Now the vertex normal is normalised
    before interpolation: world and object space agree exactly (measured 0.0) and the error is
    the interpolation's (RMSE 2.35 at scale 2 against 1.95 at scale 1, where the sphere covers
    fewer pixels). Tolerances: 0.1 step between the spaces; within 0.5 step RMSE of scale 1."""
    world, world_stats = _render(session, 32, "false", scale=2, space="world")
    obj, _ = _render(session, 32, "false", scale=2, space="object")
    eye, _ = _render(session, 32, "false", scale=2, space="eye")
    _, unscaled = _render(session, 32, "false", scale=1, space="world")
    assert difference(world, obj).max() < 0.1 and difference(world, eye).max() < 0.1
    assert world_stats.rmse_steps < unscaled.rmse_steps + 0.5, (world_stats, unscaled)
    # And it still shows the interpolation's cost: the renormalised render is far better.
    _, renormalised = _render(session, 32, "true", scale=2, space="world")
    assert world_stats.rmse_steps > 5 * renormalised.rmse_steps, (world_stats, renormalised)


NON_UNIFORM = """
camera: {{position: [0.3, 0.4, 5], target: [0, 0, 0], fov: 45}}
lights: [{{type: point, position: [2, 2, 3]}}, {{type: directional, direction: [1, -0.5, -1], intensity: 0.5}}]
objects: [{{mesh: sphere, detail: 32, rotate: [10, 20, 0], scale: [4, 0.25, 1], material: {{color: [0.8, 0.3, 0.2], ks: 0.5, shininess: 32}}}}]
shading: {{model: blinn-phong, space: {space}}}
render: {{size: [128, 128], background: [0, 0, 0, 0]}}
"""


@pytest.mark.parametrize("space", ["world", "eye"])
def test_per_fragment_accuracy_under_non_uniform_scale(session, space):
    """Interpolation is linear and so is the normal matrix: interpolating the unnormalised M^-T n
    of the vertices gives exactly M^-T times the interpolated object-space normal, the best a
    per-fragment normal can be. Normalising each vertex's first weights the vertices by 1/|M^-T n|
    and bends the result. Measured (detail 32, scale [4, 0.25, 1], 128x128), RMSE / max steps:
    0.43 / 4.7 with v_normal = N (glsl/forward.vert now), 0.92 / 12.6 with v_normal =
    safe_normalize(N) (as it was for a while, and as it is now only for renormalize: false); at
    detail 16: 1.82 / 21.2 against 3.06 / 43.5. Bound: the former, with room: RMSE 0.6, max 7,
    which the latter fails."""
    scene = resolve(scene_from_text(NON_UNIFORM.format(space=space)))
    img = session.render(scene)
    ref = reference_image(scene)
    stats = error_stats(img, ref.rgba, img[..., 3] > 0, ref.mask)
    assert stats.rmse_steps < 0.6 and stats.max_steps < 7.0, stats
