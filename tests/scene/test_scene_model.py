"""Valid scenes: defaults, overrides, per-object shading, and the parent hierarchy."""

from __future__ import annotations

import numpy as np
import pytest

from lighthouse import maths
from lighthouse.errors import SceneError
from lighthouse.scene import resolve, scene_from_text


def test_a_scene_of_one_sphere_gets_a_framing_camera_and_one_white_light(session):
    scene = resolve(scene_from_text("objects: [{mesh: sphere}]\nrender: {background: [0, 0, 0, 0]}"))
    assert len(scene.lights) == 1 and scene.lights[0].type == "point"
    np.testing.assert_array_equal(scene.lights[0].radiance, [1, 1, 1])
    img = session.render(scene)
    cover = img[..., 3] > 0
    rows, cols = np.nonzero(cover)
    # Framed: all of the sphere is in view (no covered pixel on the border), and it fills the frame.
    assert rows.min() > 0 and cols.min() > 0 and rows.max() < 511 and cols.max() < 511
    assert cover.mean() > 0.4
    assert img[..., :3][cover].max() > 0.5  # lit


def test_forward_kinematics_composes_parent_matrices():
    text = """
objects:
  - {name: rig, mesh: null, translate: [1, 0, 0], rotate: [0, 90, 0]}
  - {name: arm, mesh: null, parent: rig, translate: [0, 2, 0], scale: 2}
  - {name: hand, parent: arm, translate: [1, 0, 0]}
lights: [{type: point, parent: hand, position: [0, 0, 0]}]
"""
    scene = resolve(scene_from_text(text))
    hand = scene.nodes[0]
    rig = maths.local_matrix((1, 0, 0), (0, 90, 0), 1)
    arm = maths.local_matrix((0, 2, 0), (0, 0, 0), 2)
    expected = rig @ arm @ maths.local_matrix((1, 0, 0), (0, 0, 0), 1)
    np.testing.assert_allclose(hand.matrix, expected)
    # The hand's origin: rig turns +X into -Z, the arm lifts by 2 and doubles the hand's offset.
    np.testing.assert_allclose(maths.transform_point(hand.matrix, (0, 0, 0)), (1, 2, -2), atol=1e-12)
    np.testing.assert_allclose(scene.lights[0].position, (1, 2, -2), atol=1e-12)


def test_object_shading_overrides_only_its_own_keys():
    text = """
shading: {model: phong, precision: vertex, space: eye}
objects:
  - {name: a}
  - {name: b, shading: {precision: face}}
"""
    a, b = resolve(scene_from_text(text)).nodes
    assert (a.shading.model, a.shading.precision, a.shading.space) == ("phong", "vertex", "eye")
    assert (b.shading.model, b.shading.precision, b.shading.space) == ("phong", "face", "eye")


def test_set_overrides_edit_by_path_and_by_name():
    text = "objects: [{name: ball, material: {ks: 0.5}}, {name: box, mesh: cube}]"
    f = scene_from_text(
        text,
        overrides=[
            "objects.ball.material.ks=0.2",
            "objects[1].translate=[1, 2, 3]",
            "render.size=[64, 32]",
            "shading.model=lambert",
        ],
    )
    s = f.scene
    assert s.objects[0].material.ks == 0.2 and s.objects[1].translate == (1, 2, 3)
    assert s.render.size == (64, 32) and s.objects[1].shading.model == "lambert"


def test_set_with_an_unknown_name_is_an_error():
    with pytest.raises(SceneError, match=r"--set objects.ghost.scale: objects has no item named 'ghost'"):
        scene_from_text("objects: [{name: ball}]", overrides=["objects.ghost.scale=2"])


def test_every_enumerated_key_lists_the_models_own_values_in_its_error():
    """convert.CHOICES is walked from the model (no vocabulary re-listed there): for each Literal
    key of the scene model, a wrong value's error lists exactly the Literal's values."""
    import typing

    from lighthouse.scene import model
    from lighthouse.scene.convert import CHOICES

    found: dict[str, tuple] = {}
    for struct in (model.Camera, model.Material, model.Shading, model.Render, model.Object, model.Ramp):
        for name, hint in typing.get_type_hints(struct, include_extras=True).items():
            t = hint.__origin__ if typing.get_origin(hint) is typing.Annotated else hint
            if typing.get_origin(t) is typing.Literal:
                found[name] = typing.get_args(t)
    assert found and all(CHOICES[k] == v for k, v in found.items()), (found, CHOICES)
    assert CHOICES["type"] == tuple(model.LIGHT_TYPES) and CHOICES["method"] == model.OUTLINE_METHODS
    assert "detail" not in CHOICES  # an int or auto: no enum
