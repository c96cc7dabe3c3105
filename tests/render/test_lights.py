"""Light types: a spot lights only inside its cone (exactly black outside), a directional light is
the same everywhere on a plane, a point light falls off by its attenuation."""

from __future__ import annotations

import math

import numpy as np

from lighthouse.exact.scene import reference_image
from lighthouse.scene import resolve, scene_from_text
from tests.helpers import STEP, assert_close, covered

FLOOR = """
camera: {{position: [0, 4, 4], target: [0, 0, 0], fov: 50}}
lights: [{light}]
objects: [{{mesh: plane, detail: 16, scale: 3, material: {{color: [1, 1, 1], ka: 0, kd: 1, ks: 0}}}}]
shading: {{model: {model}}}
render: {{size: [160, 160], background: [0, 0, 0, 0]}}
"""


def test_spot_light_is_black_outside_its_cone(session):
    light = "{type: spot, position: [0.5, 2, 0], direction: [0, -1, 0], inner: 15, outer: 25}"
    scene = resolve(scene_from_text(FLOOR.format(light=light, model="phong")))
    img = session.render(scene)
    ref = reference_image(scene)
    # The angle of each visible floor point from the cone's axis, from the exact hit positions.
    to_p = ref.position - np.array([0.5, 2, 0])
    cos_angle = -to_p[..., 1] / np.linalg.norm(to_p, axis=-1)
    outside = ref.mask & (cos_angle < math.cos(math.radians(25.5)))  # half a degree clear of the edge
    inside = ref.mask & (cos_angle > math.cos(math.radians(14.5)))
    assert outside.sum() > 1000 and inside.sum() > 100
    assert np.all(img[..., :3][outside] == 0.0)  # exactly black, not merely dark
    assert img[..., :3][inside].min() > 0.2
    # measured 0.00005 steps; the 0.01 floor
    assert_close("spot", img, ref.rgba, covered(img, ref.mask), rmse=0.01 * STEP, frac=0.001)


def test_directional_light_is_uniform_on_a_plane(session):
    light = "{type: directional, direction: [-1, -2, -0.5]}"
    img = session.render(resolve(scene_from_text(FLOOR.format(light=light, model="lambert"))))
    lit = img[..., 0][img[..., 3] > 0]
    expected = 2 / np.linalg.norm([-1, -2, -0.5])  # N.L with N = +Y
    np.testing.assert_allclose(lit, expected, atol=1e-5)


def test_point_light_attenuation_matches_reference(session):
    light = "{type: point, position: [0, 1, 0], attenuation: [0.5, 0.3, 0.8], intensity: 2}"
    scene = resolve(scene_from_text(FLOOR.format(light=light, model="lambert")))
    img = session.render(scene)
    ref = reference_image(scene)
    # measured 0.00002 steps; the 0.01 floor
    assert_close("point-attenuation", img, ref.rgba, covered(img, ref.mask), rmse=0.01 * STEP, frac=0.001)
    centre, corner = img[80, 80, 0], img[img[..., 3] > 0][:, 0].min()
    assert centre > 5 * corner  # it does fall off
