"""Cut-outs (material.alpha_mode: mask; glTF's alphaMode MASK): where alpha, the material's times
the albedo map's, is under alpha_cutoff the object is not there, in every pass (the forward pass
at every precision, screen space's geometry pass, the shadow maps) and in the reference's rays.

The scene: a red square whose map is transparent on its left half, over a blue floor, lit by a
shadowed directional light from above: through the cut half the floor shows, lit, and only the
kept half casts a shadow. Pixels worked out by hand, away from the cut's edge, where filtering
decides (the bilinear alpha crosses the cutoff at u = 1/2 in both the renderer and the reference)."""

from __future__ import annotations

import numpy as np
import pytest
from PIL import Image

from lighthouse.exact.scene import reference_image
from lighthouse.scene import load_scene, resolve, scene_from_text
from tests.helpers import STEP, assert_close
from tests.mesh_builders import quad, write_gltf

SCENE = """
camera: {{position: [0, 6, 0.001], target: [0, 0, 0], projection: orthographic, height: 4}}
lights: [{{type: directional, direction: [0, -1, 0], shadow: true}}]
objects:
  - {{mesh: plane, translate: [0, 0.5, 0], material: {{color: [1, 0, 0], {material}}}}}
  - {{mesh: plane, scale: 2, material: {{color: [0, 0, 1]}}}}
shading: {{model: lambert, precision: {precision}, space: {space}}}
render: {{size: [64, 64], background: [0, 0, 0, 0]}}
"""
MAPPED = "albedo_map: cut.png, alpha_mode: mask"


@pytest.fixture()
def folder(tmp_path, monkeypatch):
    rgba = np.zeros((8, 8, 4), np.uint8)
    rgba[..., :3], rgba[:, 4:, 3] = 255, 255  # white; transparent left half (u < 1/2), opaque right
    Image.fromarray(rgba, "RGBA").save(tmp_path / "cut.png")
    monkeypatch.chdir(tmp_path)
    return tmp_path


def pixel(x: float, z: float) -> tuple[int, int]:
    """The pixel (row, column) showing world (x, z) from above: 64 pixels over 4 units."""
    return int((z + 2) / 4 * 64), int((x + 2) / 4 * 64)


@pytest.mark.parametrize(
    ("precision", "space"),
    [("fragment", "world"), ("vertex", "eye"), ("face", "world"), ("fragment", "screen")],
)
def test_the_cut_half_shows_the_lit_floor_and_casts_no_shadow(session, folder, precision, space):
    scene = resolve(scene_from_text(SCENE.format(material=MAPPED, precision=precision, space=space)))
    image = session.render(scene)[..., :3]
    kept, cut = image[pixel(0.5, 0.0)], image[pixel(-0.5, 0.0)]
    np.testing.assert_allclose(kept, [1, 0, 0], atol=1e-5)  # the square: albedo x N.L = 1
    np.testing.assert_allclose(cut, [0, 0, 1], atol=1e-5)  # through the hole, the floor, lit
    # The floor beside the square is lit either way; the same floor under the square is hidden.
    np.testing.assert_allclose(image[pixel(1.5, 0.0)], [0, 0, 1], atol=1e-5)


def test_only_the_kept_half_casts_a_shadow(session, folder):
    """The light leans (x, so the square's shadow falls beside it on the floor): the shadow of the
    cut half is lit floor, of the kept half dark (Lambert has no ambient)."""
    text = SCENE.format(material=MAPPED, precision="fragment", space="world").replace(
        "direction: [0, -1, 0]", "direction: [1, -1, 0]"
    )
    image = session.render(resolve(scene_from_text(text)))[..., :3]
    # The square spans x, z in [-1, 1] at y = 0.5: its shadow is moved +0.5 in x on the floor.
    # Floor points in the shadow's uncovered strip x in (1, 1.5): under the kept half's shadow.
    np.testing.assert_allclose(image[pixel(1.3, 0.0)], [0, 0, 0], atol=1e-5)
    np.testing.assert_allclose(image[pixel(1.7, 0.0)], [0, 0, 1 / np.sqrt(2)], atol=1e-5)


@pytest.mark.parametrize("precision", ["fragment", "face"])
def test_the_render_matches_the_reference(session, folder, precision):
    text = SCENE.format(material=MAPPED, precision=precision, space="world").replace(
        "direction: [0, -1, 0]", "direction: [0.4, -1, 0.3]"
    )
    scene = resolve(scene_from_text(text))
    gl, ref = session.render(scene), reference_image(scene)
    # through the hole, the lit floor: its blue x N.L = 1 / |(0.4, -1, 0.3)|
    np.testing.assert_allclose(ref.rgba[pixel(-0.5, 0.0)][:3], [0, 0, 1 / np.linalg.norm([0.4, 1, 0.3])])
    # measured: equal (RMSE 0: flat faces, every edge decided at the same pixel centres); the
    # 0.01-step floor
    assert_close(f"alpha-mask-{precision}", gl, ref.rgba, ref.mask, rmse=0.01 * STEP, frac=0.001)


@pytest.mark.parametrize(("alpha", "drawn"), [(0.3, False), (0.7, True)])
def test_without_a_map_the_material_alpha_decides(session, folder, alpha, drawn):
    scene = resolve(
        scene_from_text(
            SCENE.format(material=f"alpha: {alpha}, alpha_mode: mask", precision="fragment", space="world")
        )
    )
    image = session.render(scene)[..., :3]
    expected = [1, 0, 0] if drawn else [0, 0, 1]
    np.testing.assert_allclose(image[pixel(-0.5, 0.0)], expected, atol=1e-5)
    ref = reference_image(scene).rgba[..., :3]
    np.testing.assert_allclose(ref[pixel(-0.5, 0.0)], expected, atol=1e-9)


def test_a_gltf_mask_and_blend_are_read(tmp_path):
    materials = [
        {
            "alphaMode": "MASK",
            "alphaCutoff": 0.25,
            "pbrMetallicRoughness": {"baseColorFactor": [1, 1, 1, 0.5]},
        },
        {"alphaMode": "BLEND", "doubleSided": True},
    ]
    write_gltf(
        tmp_path / "m.gltf",
        [{**quad(), "material": 0}, {**quad(), "material": 1}],
        [{"mesh": 0}, {"mesh": 1}],
        materials,
    )
    (tmp_path / "s.yaml").write_text("objects: [{mesh: m.gltf}]\n")
    masked, blended = resolve(load_scene(tmp_path / "s.yaml")).nodes
    m = masked.material
    assert (m.alpha_mode, m.alpha_cutoff, m.alpha) == ("mask", 0.25, 0.5)
    assert blended.material.alpha_mode == "blend"  # drawn see-through (tests/render/test_blend.py)
    assert blended.unused == ()
    assert not any("transparency" in u for u in masked.unused)


def test_a_masked_mesh_lets_the_rays_through_to_what_is_behind(session, folder):
    """A glTF quad (a mesh: the reference steps its rays past each cut-out triangle) with the
    half-transparent map, in front of a second, opaque quad: through the hole, the one behind."""
    buf = (folder / "cut.png").read_bytes()  # the fixture's map, embedded
    write_gltf(
        folder / "m.gltf",
        [{**quad(2.0, z=0.5), "material": 0}, {**quad(2.0), "material": 1}],
        [{"mesh": 0}, {"mesh": 1}],
        [
            {"alphaMode": "MASK", "doubleSided": True, "pbrMetallicRoughness": {"baseColorTexture": {"index": 0},
                                                                                 "baseColorFactor": [1, 0, 0, 1]}},
            {"doubleSided": True, "pbrMetallicRoughness": {"baseColorFactor": [0, 0, 1, 1]}},
        ],
        images=[buf],
        textures=[{"source": 0}],
    )  # fmt: skip
    scene = resolve(scene_from_text(
        "camera: {position: [0, 0, 5], target: [0, 0, 0], projection: orthographic, height: 4}\n"
        "lights: [{type: directional, direction: [0, 0, -1]}]\nobjects: [{mesh: m.gltf}]\n"
        "shading: {model: lambert}\nrender: {size: [64, 64], background: [0, 0, 0, 0]}\n"
    ))  # fmt: skip
    gl, ref = session.render(scene), reference_image(scene)
    left, right = (32, 24), (32, 40)  # (row, column) at x = -0.5 and x = +0.5 of the front quad
    for image in (gl, ref.rgba):
        np.testing.assert_allclose(image[left][:3], [0, 0, 1], atol=1e-5)  # the quad behind
        np.testing.assert_allclose(image[right][:3], [1, 0, 0], atol=1e-5)  # the cut-out's kept half
    # measured: equal (RMSE 0); the 0.01-step floor
    assert_close("alpha-mask-mesh", gl, ref.rgba, ref.mask, rmse=0.01 * STEP, frac=0.001)
