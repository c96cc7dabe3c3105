"""Lighting in object, world and eye space: the same image for rigid and uniform-scale transforms
(lights and the eye moved in with the inverse matrices), and a measured, warned failure under
non-uniform scale in object space."""

from __future__ import annotations

import numpy as np
import pytest

from lighthouse.scene import resolve, scene_from_text
from tests.helpers import STEP

SCENE = """
camera: {{position: [1, 2, 6], target: [0, 0.3, 0], fov: 40}}
lights:
  - {{type: point, position: [2, 3, 3], attenuation: [1, 0.1, 0.02]}}
  - {{type: directional, direction: [1, -1, -0.5], intensity: 0.5}}
  - {{type: spot, position: [-2, 3, 1], direction: [2, -3, -1], inner: 12, outer: 22}}
objects:
  - {{name: rig, mesh: null, translate: [0.2, 0.1, -0.3], rotate: [10, 35, -5], scale: 1.3}}
  - {{name: ball, parent: rig, mesh: sphere, detail: 32, translate: [0.5, 0, 0], rotate: [0, 0, 20], scale: {scale}}}
  - {{name: floor, mesh: plane, detail: 4, translate: [0, -1.2, 0], scale: 3, rotate: [0, 20, 0]}}
shading: {{model: blinn-phong, precision: {precision}, space: {space}}}
render: {{size: [160, 120], background: [0, 0, 0, 0]}}
"""


def render(session, space, precision="fragment", scale="0.8"):
    scene = resolve(scene_from_text(SCENE.format(space=space, precision=precision, scale=scale)))
    return scene, session.render(scene)


@pytest.mark.parametrize("precision", ["face", "vertex", "fragment"])
def test_three_spaces_agree_for_rigid_and_uniform_scale(session, precision):
    _, world = render(session, "world", precision)
    for space in ("object", "eye"):
        _, other = render(session, space, precision)
        # float32 transforms in a different order: agreement to well under one 8-bit step
        assert np.abs(other - world).max() < 0.1 * STEP, (space, np.abs(other - world).max() / STEP)
    assert world[..., :3].max() > 0.5  # the scene is lit: agreement is not of two black images


def test_object_space_under_non_uniform_scale_is_wrong_and_warned(session):
    scene, obj = render(session, "object", scale="[0.6, 1.4, 0.8]")
    _, world = render(session, "world", scale="[0.6, 1.4, 0.8]")
    assert any("non-uniform scale" in w and "ball" in w for w in scene.warnings)
    error = np.abs(obj - world)[..., :3].max()
    assert error > 10 * STEP  # measured: the distorted normals visibly change the shading
    _, uniform = render(session, "object")
    assert not resolve(
        scene_from_text(SCENE.format(space="object", precision="fragment", scale="0.8"))
    ).warnings
    assert uniform[..., :3].max() > 0
