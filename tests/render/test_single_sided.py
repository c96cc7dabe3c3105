"""A single-sided material (glTF's doubleSided: false, every glTF material's default, or
material.double_sided: false in the scene) culls an open mesh's back faces: what lies behind them
shows, in the renderer and in the reference alike (its eye rays pass through a back face). Its
shadow is still cast by both faces, as the shadow pass draws them (and the reference's shadow rays
stop at either). Before, glTF's doubleSided was listed as unused and every back face was drawn.

The scene: two quads, the near one turned away from the eye (its back toward it), the far one
facing it and offset so that part of it lies behind the near one."""

from __future__ import annotations

import numpy as np
import pytest

from lighthouse.exact.scene import reference_image
from lighthouse.scene import resolve, scene_from_text
from tests.mesh_builders import quad, write_gltf

SCENE = """
camera: {{position: [0, 0, 3], target: [0, 0, 0]}}
lights: [{{type: point, position: [1, 1, 2]}}]
objects: [{{mesh: q.gltf{extra}}}]
shading: {{space: {space}, precision: {precision}}}
render: {{size: [64, 64]}}
"""
NEAR_TURNED_AWAY = {"translation": [0, 0, 0.5], "rotation": [0, 1, 0, 0]}  # half a turn about y
FAR = {"translation": [0.3, 0, -0.5]}
BEHIND_THE_NEAR = (32, 40)  # (row, column): inside both quads' images


def quads(tmp_path, double_sided: bool | None):
    material = {} if double_sided is None else {"doubleSided": double_sided}
    nodes = [{"mesh": 0, **NEAR_TURNED_AWAY}, {"mesh": 0, **FAR}]
    write_gltf(tmp_path / "q.gltf", [{**quad(), "material": 0}], nodes, [material])


def render(session, tmp_path, extra="", space="world", precision="fragment"):
    text = SCENE.format(extra=extra, space=space, precision=precision)
    scene = resolve(scene_from_text(text, str(tmp_path / "s.yaml")))
    return scene, session.render(scene), reference_image(scene).rgba.reshape(64, 64, 4)


@pytest.mark.parametrize(("space", "atol"), [("world", 2e-5), ("screen", 2.4e-4)])
def test_the_back_of_a_single_sided_quad_is_not_drawn(session, tmp_path, space, atol):
    """Measured against the reference: 6.4e-6 at most (world), 7.9e-5 (screen's 16-bit buffer)."""
    found = {}
    for double_sided in (None, False, True):  # None: the spec's default, single-sided
        quads(tmp_path, double_sided)
        _, img, ref = render(session, tmp_path, space=space)
        np.testing.assert_allclose(img[..., :3], ref[..., :3], atol=atol)
        found[double_sided] = img[BEHIND_THE_NEAR][:3]
    # Single-sided: the far quad's front shows there (0.766); double-sided: the near quad's back,
    # lit by its flipped normal from nearer the light's side (0.639).
    np.testing.assert_array_equal(found[None], found[False])
    assert found[False][0] == pytest.approx(0.766, abs=0.005) and found[True][0] == pytest.approx(
        0.639, abs=0.005
    )


def test_the_scene_turns_the_files_culling_off(session, tmp_path):
    quads(tmp_path, False)
    scene, img, ref = render(session, tmp_path, extra=", material: {double_sided: true}")
    assert all(n.material.double_sided for n in scene.nodes)
    np.testing.assert_allclose(img[..., :3], ref[..., :3], atol=2e-5)
    assert img[BEHIND_THE_NEAR][0] == pytest.approx(0.639, abs=0.005)  # the near quad's back again


@pytest.mark.parametrize("precision", ["vertex", "face", "fragment"])
def test_the_culled_quad_leaves_the_image_of_the_far_one_alone(session, tmp_path, precision):
    """Its back is all the eye could see of the near quad: culled, the image is the far quad's."""
    quads(tmp_path, False)
    _, both, _ = render(session, tmp_path, precision=precision)
    write_gltf(tmp_path / "q.gltf", [{**quad(), "material": 0}], [{"mesh": 0, **FAR}], [{}])
    _, alone, _ = render(session, tmp_path, precision=precision)
    np.testing.assert_array_equal(both, alone)


SHADOWED = """
camera: {position: [0, 3, 3], target: [0, 0, 0]}
lights: [{type: directional, direction: [0, -1, 0], shadow: true}]
objects:
  - {mesh: q.gltf, translate: [0, 1, 0], rotate: [90, 0, 0]}
  - {mesh: plane, scale: 3}
render: {size: [96, 96]}
"""


def test_a_single_sided_quad_casts_its_shadow_from_its_back(session, tmp_path):
    """The quad faces down (its back to the light above): culled from the eye's side, it still
    shades the floor, as the reference's shadow rays say. Measured: 0.4% of pixels differ by more
    than two steps (along the shadow's edge), the shadow's centre at ambient in both."""
    write_gltf(tmp_path / "q.gltf", [{**quad(), "material": 0}], [{"mesh": 0}], [{}])
    scene = resolve(scene_from_text(SHADOWED, str(tmp_path / "s.yaml")))
    img, ref = session.render(scene), reference_image(scene).rgba.reshape(96, 96, 4)
    off = np.abs(img[..., :3] - ref[..., :3]).max(axis=2) > 2 / 255
    assert off.mean() < 0.012, off.mean()
    floor = ref[..., :3].mean(axis=2)
    shadowed = floor < 0.5 * np.median(floor[floor > 0])
    assert shadowed.sum() > 300  # the shadow is there, not a few pixels


def test_explain_says_which_parts_are_single_sided(tmp_path):
    from lighthouse.frame.explain import explain

    quads(tmp_path, False)
    text = "\n".join(explain(resolve(scene_from_text("objects: [{mesh: q.gltf}]", str(tmp_path / "s.yaml")))))
    assert text.count("; single-sided: back faces culled") == 2
    quads(tmp_path, True)
    text = "\n".join(explain(resolve(scene_from_text("objects: [{mesh: q.gltf}]", str(tmp_path / "s.yaml")))))
    assert "single-sided" not in text


def test_the_scenes_own_plane_single_sided_from_below(session):
    """A plane primitive's front is +y: seen from below with double_sided false, nothing is drawn;
    the reference's plane agrees (its rays pass through the back)."""
    text = """
camera: {position: [0.2, -3, 0.5], target: [0, 0, 0]}
lights: [{type: point, position: [0, -2, 0]}]
objects: [{mesh: plane, material: {double_sided: %s}}]
render: {size: [32, 32], background: [0, 0, 0, 0]}
"""
    for double, covered in (("true", True), ("false", False)):
        scene = resolve(scene_from_text(text % double))
        img, ref = session.render(scene), reference_image(scene)
        assert bool((img[..., 3] > 0).any()) is covered and bool(ref.mask.any()) is covered
