"""Object-space lighting under non-uniform scale: the lights are moved in with M^-1, the normals are
not moved at all, so angles are wrong; world and eye space carry the normals with the inverse
transpose and stay exact. The guard is the warning, which names the object and the way out.

Measured on llvmpipe (128x128, sphere detail 64, scale [2, 0.5, 1], Blinn-Phong, two lights), in
8-bit steps against the exact reference: object space RMSE 29.3, max 158.3, 95% of pixels off by
more than a step; world and eye space RMSE 0.053, max 0.67 (glsl/forward.vert interpolates
M^-T n unnormalised; normalising it per vertex first gave 0.09 / 1.7, see test_renormalize.py);
world against eye at most 0.0037. Under uniform scale 2 object space is exact again (object
against world: 0.0039).
"""

from __future__ import annotations

import pytest

from lighthouse.exact.scene import reference_image
from lighthouse.metrics import difference, error_stats
from lighthouse.scene import resolve, scene_from_text

SCENE = """
camera: {{position: [0.3, 0.4, 5], target: [0, 0, 0], fov: 45}}
lights:
  - {{type: point, position: [2, 2, 3]}}
  - {{type: directional, direction: [1, -0.5, -1], intensity: 0.5}}
objects:
  - {{name: squashed, mesh: sphere, detail: 64, rotate: [10, 20, 0], scale: {scale}, material: {{color: [0.8, 0.3, 0.2], ks: 0.5, shininess: 32}}}}
shading: {{model: blinn-phong, space: {space}}}
render: {{size: [128, 128], background: [0, 0, 0, 0]}}
"""


def _render(session, scale, space):
    scene = resolve(scene_from_text(SCENE.format(scale=scale, space=space)))
    img = session.render(scene)
    ref = reference_image(scene)
    return scene, img, error_stats(img, ref.rgba, img[..., 3] > 0, ref.mask)


@pytest.fixture(scope="module")
def squashed(session):
    return {space: _render(session, "[2, 0.5, 1]", space) for space in ("object", "world", "eye")}


def test_object_space_is_wrong_under_non_uniform_scale(squashed):
    _, _, stats = squashed["object"]
    # Measured RMSE 29.3 steps, max 158.3, 95.0% of pixels over a step: not a rounding matter.
    # Asserted at the README's figures (RMSE 29, max 158, 95%), to their rounding and a little.
    assert 28.0 < stats.rmse_steps < 30.5, stats
    assert 155.0 < stats.max_steps < 161.0, stats
    assert 0.94 < stats.frac_over_step < 0.96, stats


def test_world_and_eye_space_stay_exact(squashed):
    for space in ("world", "eye"):
        _, _, stats = squashed[space]
        # Tolerance 0.08 step RMSE, 1.2 steps max (the tessellation at detail 64); measured 0.053 /
        # 0.67. Tight enough to fail the per-vertex normalised normal (0.09 / 1.7).
        assert stats.rmse_steps < 0.08 and stats.max_steps < 1.2, (space, stats)
    # World against eye: one change of basis apart; measured 0.0037 steps, allowed 0.01 (README).
    assert difference(squashed["world"][1], squashed["eye"][1]).max() < 0.01
    # And object space is far from both: measured 158 steps against world.
    assert difference(squashed["object"][1], squashed["world"][1]).max() > 50


def test_the_warning_names_the_object_only_for_object_space(squashed):
    warnings = squashed["object"][0].warnings
    assert len(warnings) == 1, warnings
    assert "squashed" in warnings[0] and "non-uniform scale" in warnings[0], warnings[0]
    assert "shading.space: world or eye" in warnings[0]  # it names the way out
    line = next(i for i, t in enumerate(SCENE.splitlines(), 1) if "name: squashed" in t)
    assert warnings[0].startswith(f"<scene>:{line}:"), warnings[0]  # located at the object
    for space in ("world", "eye"):
        assert not squashed[space][0].warnings, squashed[space][0].warnings


def test_uniform_scale_is_exact_in_object_space_and_not_warned(session):
    obj_scene, obj, obj_stats = _render(session, 2, "object")
    _, world, _ = _render(session, 2, "world")
    assert not obj_scene.warnings, obj_scene.warnings
    # Measured 0.0039 steps apart (attenuation sees world distances through the scale factor).
    assert difference(obj, world).max() < 0.01
    assert obj_stats.rmse_steps < 0.25, obj_stats
