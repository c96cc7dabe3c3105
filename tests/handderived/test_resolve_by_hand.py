"""What ``resolve`` derives on its own, each worked out here: the default light's place, the
camera's defaults and its parent, a directional light carried by a parent, the depth warning's
threshold and figure, the object-space warning."""

from __future__ import annotations

import math
import re

import numpy as np
import pytest

from lighthouse.scene import resolve, scene_from_text
from tests.handderived.floor import point_light, unit, world_points
from tests.handderived.hand import local

CAMERA = "camera: {position: [0, 4, 0], target: [0, 0, 0], up: [0, 0, -1], projection: orthographic, height: 4}\n"


def test_the_default_light_is_above_and_left_of_the_eye(session):
    """With no lights: a white point light at eye + |target - eye| / 2 * (up - right). For the floor
    camera (forward -Y, right +X, up -Z, 4 away) that is (-2, 4, -2)."""
    text = CAMERA + "objects: [{mesh: plane, detail: 1, scale: 4, material: {color: [1, 1, 1]}}]\nshading: {model: lambert}\nrender: {size: [64, 48]}"
    scene = resolve(scene_from_text(text))
    assert len(scene.lights) == 1 and scene.lights[0].type == "point"
    np.testing.assert_allclose(scene.lights[0].position, [-2, 4, -2], atol=1e-12)
    img = session.render(scene)[..., :3]
    L, _ = point_light([-2, 4, -2], world_points())
    np.testing.assert_allclose(img, np.repeat(L[..., 1:2], 3, axis=-1), rtol=2e-4, atol=2e-5)


def test_a_given_target_is_kept_and_the_eye_framed_along_plus_z():
    """A cube of half-size 2 at the origin seen from target (1, 2, 3): its corner (-2, -2, 2) is
    at (-3, -4, -1) from the target and needs d >= -1 + 4 / (0.9 tan 30 deg), the largest of the
    eight (the corners with z = +2 are nearer the eye but 1 nearer the axis: -1 + ... beats
    z - 3 + |y - 2| / ... for every other corner)."""
    scene = resolve(scene_from_text("camera: {target: [1, 2, 3], fov: 60}\nobjects: [{mesh: cube, scale: 2}]"))
    t = 0.9 * math.tan(math.radians(30))
    corners = [(x, y, z) for x in (-2, 2) for y in (-2, 2) for z in (-2, 2)]
    d = max(z - 3 + max(abs(x - 1), abs(y - 2)) / t for x, y, z in corners)
    assert d == pytest.approx(-1 + 4 / t)
    np.testing.assert_allclose(scene.view.target, [1, 2, 3])
    np.testing.assert_allclose(scene.view.position, [1, 2, 3 + d], atol=1e-6)


def test_a_given_orthographic_height_is_kept():
    scene = resolve(scene_from_text("camera: {projection: orthographic, height: 7.5}\nobjects: [{mesh: sphere}]"))
    assert scene.view.height == 7.5


def test_a_parented_camera_is_carried_by_its_parent():
    text = """
camera: {parent: rig, position: [0, 0, 5], target: [0, 0, 0], up: [0, 1, 0]}
objects:
  - {name: rig, mesh: null, translate: [1, 2, 3], rotate: [10, 70, 0], scale: 2}
  - {mesh: sphere}
"""
    scene = resolve(scene_from_text(text))
    m = local((1, 2, 3), (10, 70, 0), (2, 2, 2))
    np.testing.assert_allclose(scene.view.position, (m @ [0, 0, 5, 1])[:3], atol=1e-9)
    np.testing.assert_allclose(scene.view.target, [1, 2, 3], atol=1e-9)
    np.testing.assert_allclose(unit(scene.view.up), unit(m[:3, :3] @ [0, 1, 0]), atol=1e-9)


def test_a_parented_directional_light_turns_with_its_parent(session):
    """direction [0, -1, 0] under rotate [0, 0, 30] travels along Rz(30) (0, -1, 0) = (sin 30, -cos 30, 0)."""
    text = CAMERA + """
lights: [{type: directional, parent: rig, direction: [0, -1, 0], intensity: 0.9}]
shading: {model: lambert}
render: {size: [64, 48]}
objects:
  - {name: rig, mesh: null, rotate: [0, 0, 30], translate: [5, 5, 5], scale: 3}
  - {mesh: plane, detail: 1, scale: 4, material: {color: [1, 1, 1]}}
"""
    scene = resolve(scene_from_text(text))
    np.testing.assert_allclose(scene.lights[0].direction, [0.5, -math.sqrt(3) / 2, 0], atol=1e-12)
    img = session.render(scene)[..., 0]
    np.testing.assert_allclose(img, 0.9 * math.sqrt(3) / 2, rtol=2e-4)


@pytest.mark.parametrize(("near", "far", "warned"), [(0.1, 100, False), (0.01, 999, False), (1e-3, 101, True), (1e-4, 1e4, True)])
def test_the_depth_warning_starts_past_a_ratio_of_1e5_and_states_the_resolution(near, far, warned):
    """At eye distance z a 24-bit buffer resolves z^2 / (near 2^24) (1 - near / far)."""
    # The eye 10 from its target, neither at the origin: z is their distance, not a position's length.
    text = f"camera: {{position: [3, 4, 10], target: [3, 4, 0], near: {near}, far: {far}}}\nobjects: [{{mesh: sphere}}]"
    warnings = [w for w in resolve(scene_from_text(text)).warnings if "depth buffer" in w]
    assert bool(warnings) == warned
    if warned:
        stated = float(re.search(r"resolves about ([0-9.e+-]+) world units", warnings[0]).group(1))
        assert stated == pytest.approx(100 / (near * 2**24) * (1 - near / far), rel=0.05)
        assert f"{far / near:.0e}" in warnings[0]


@pytest.mark.parametrize(("scale", "space", "warned"), [
    ("[1, 2, 1]", "object", True), ("2", "object", False), ("[1, 2, 1]", "world", False), ("[1, 1, 1.001]", "object", True),
])
def test_object_space_warns_exactly_under_non_uniform_scale(scale, space, warned):
    text = f"objects: [{{name: ball, mesh: sphere, scale: {scale}, shading: {{space: {space}}}}}]"
    warnings = [w for w in resolve(scene_from_text(text)).warnings if "non-uniform scale" in w]
    assert bool(warnings) == warned and all("ball" in w for w in warnings)


def test_a_parent_s_non_uniform_scale_is_seen_through_the_chain():
    text = """
objects:
  - {name: p, mesh: null, scale: [1, 3, 1]}
  - {name: kid, parent: p, mesh: sphere, shading: {space: object}}
"""
    assert any("kid" in w and "non-uniform" in w for w in resolve(scene_from_text(text)).warnings)


def test_a_scene_of_transform_only_nodes_frames_a_unit_box_at_the_origin():
    """Nothing to bound: the camera frames the box [-1, 1]^3 about the origin (1 + 1 / (0.9 tan 25))."""
    scene = resolve(scene_from_text("camera: {fov: 50}\nobjects: [{mesh: null, translate: [5, 5, 5]}]"))
    np.testing.assert_allclose(scene.view.target, [0, 0, 0])
    np.testing.assert_allclose(scene.view.position, [0, 0, 1 + 1 / (0.9 * math.tan(math.radians(25)))], atol=1e-9)


@pytest.mark.parametrize(
    ("text", "where"),
    [
        ("objects: [{mesh: sphere,\n  shading: {model: cel, ramp: {image: nowhere.png}}}]", ":2:"),  # the object's own key
        ("shading: {model: cel, ramp: {image: nowhere.png}}\nobjects: [{mesh: sphere}]", ":1:"),  # inherited from the scene
    ],
)
def test_a_missing_ramp_image_is_reported_where_it_was_written(text, where):
    from lighthouse.errors import SceneError

    with pytest.raises(SceneError) as exc:
        resolve(scene_from_text(text))
    assert str(exc.value).startswith(f"<scene>{where}") and "nowhere.png" in str(exc.value)


@pytest.mark.parametrize(("translate", "scale"), [((4, 1, -2), 1.5), ((-3, 0.5, 7), 0.1)])
def test_one_sphere_anywhere_is_framed_on_its_centre_at_its_radius(translate, scale):
    """The bounds' centre per axis (not one number for all three), and a radius below 1 kept."""
    text = f"camera: {{fov: 40}}\nobjects: [{{mesh: sphere, detail: 96, translate: {list(translate)}, scale: {scale}}}]"
    scene = resolve(scene_from_text(text))
    np.testing.assert_allclose(scene.view.target, translate, atol=1e-6)
    # The tangent cone: max over the circle y^2 + z^2 = r^2 of z + |y| / (0.9 t) is r sqrt(1 + 1 / (0.9 t)^2);
    # a sphere of detail 96 reaches it to 1e-3.
    d = scale * math.sqrt(1 + 1 / (0.9 * math.tan(math.radians(20))) ** 2)
    np.testing.assert_allclose(scene.view.position, np.add(translate, [0, 0, d]), rtol=1e-3)


def test_framed_orthographic_height_scales_with_the_radius():
    scene = resolve(scene_from_text("camera: {projection: orthographic}\nobjects: [{mesh: sphere, scale: 3}]\nrender: {size: [64, 64]}"))
    assert scene.view.height == pytest.approx(2 * 3 / 0.9)


def test_the_depth_warning_is_for_ratios_above_1e5_not_at_it():
    text = "camera: {position: [0, 0, 10], target: [0, 0, 0], near: 1, far: 100000}\nobjects: [{mesh: sphere, scale: 2}]"
    assert not [w for w in resolve(scene_from_text(text)).warnings if "depth buffer" in w]


@pytest.mark.parametrize(
    ("outline", "per_object", "post"),
    [
        ("", None, None),
        ("outline: {method: none}", None, None),
        ("outline: {method: hull}", "hull", None),
        ("outline: {method: wireframe}", "wireframe", None),
        ("outline: {method: sobel}", None, "sobel"),
        ("outline: {method: canny}", None, "canny"),
    ],
)
def test_each_outline_goes_to_its_own_pass(outline, per_object, post):
    """Hull and wireframe are drawn per object; Sobel and Canny once over the frame; none is nothing."""
    scene = resolve(scene_from_text(f"{outline}\nobjects: [{{mesh: sphere}}]"))
    node_outline = scene.nodes[0].outline
    assert (node_outline.method if node_outline else None) == per_object
    assert (scene.post_outline.method if scene.post_outline else None) == post
