"""Every lighting model per fragment against the exact reference, on a finely tessellated sphere.

Bound: RMSE below 0.17 of an 8-bit step (3x the 0.054 measured) and no more than 0.1% of pixels
off by more than one step.
Why it holds: per fragment, what remains is the mesh's own error: the facet lies inside the sphere
(sagitta ~ h^2/8 for an edge of h = pi/64 radians at detail 64, about 3e-4) and the renormalised
interpolated normal deviates by O(h^2) from the exact one, far below 1/255 in every term; the
silhouette ring, where a polygon and a circle cover different pixels, is left out (one pixel).
"""

from __future__ import annotations

import pytest

from lighthouse.exact.scene import reference_image
from lighthouse.scene import resolve, scene_from_text
from tests.helpers import STEP, assert_close, covered

SCENE = """
camera: {{position: [0.3, 0.4, 3.5], target: [0, 0, 0], fov: 45}}
lights:
  - {{type: point, position: [2, 2, 3], attenuation: [1, 0.05, 0.01]}}
  - {{type: directional, direction: [1, -0.5, -1], intensity: 0.4, color: [0.6, 0.8, 1.0]}}
  - {{type: spot, position: [-2, 1, 2], direction: [2, -1, -2], inner: 10, outer: 20, intensity: 0.7}}
objects:
  - {{mesh: sphere, detail: 64, material: {{color: [0.8, 0.3, 0.2], ka: 0.1, kd: 0.7, ks: 0.5, shininess: 32}}}}
shading: {{model: {model}, precision: fragment}}
render: {{size: [256, 256], background: [0, 0, 0, 0]}}
"""


@pytest.mark.parametrize("model", ["lambert", "half-lambert", "phong", "blinn-phong"])
def test_per_fragment_model_matches_reference(session, model):
    scene = resolve(scene_from_text(SCENE.format(model=model)))
    gl = session.render(scene)
    ref = reference_image(scene)
    mask = covered(gl, ref.mask)
    assert mask.sum() > 0.3 * mask.size  # the sphere fills the frame: the comparison means something
    # measured 0.054 steps (half-lambert); 3x
    assert_close(f"fragment-{model}", gl, ref.rgba, mask, rmse=0.17 * STEP, frac=0.001)


def test_orthographic_camera_matches_reference(session):
    text = SCENE.format(model="phong").replace("fov: 45}", "projection: orthographic, height: 2.4}")
    scene = resolve(scene_from_text(text))
    gl = session.render(scene)
    ref = reference_image(scene)
    # measured 0.048 steps; 3x
    assert_close("ortho-phong", gl, ref.rgba, covered(gl, ref.mask), rmse=0.15 * STEP, frac=0.001)


def test_plane_seen_from_below_is_lit_two_sided(session):
    text = """
camera: {position: [0.5, -3, 1], target: [0, 0, 0], up: [0, 0, -1]}
lights: [{type: point, position: [0.3, -1.5, 0.4]}]
objects: [{mesh: plane, material: {color: [0.2, 0.6, 0.9]}}]
shading: {model: blinn-phong}
render: {size: [128, 128], background: [0, 0, 0, 0]}
"""
    scene = resolve(scene_from_text(text))
    gl = session.render(scene)
    ref = reference_image(scene)
    mask = covered(gl, ref.mask)
    assert gl[..., :3][mask].mean() > 0.1  # the underside is lit, not black
    # measured 0.00017 steps; the 0.01 floor
    assert_close("plane-below", gl, ref.rgba, mask, rmse=0.01 * STEP, frac=0.001)
