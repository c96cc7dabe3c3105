"""A map on a second set of texture coordinates (glTF's texCoord 1: a baked occlusion map's),
drawn at that set in the forward pass and the reference; before, it was listed as not drawn.

Worked by hand as tests/render/test_material_maps.py: a quad filling a 4 x 4 orthographic view,
a 4 x 4 occlusion map whose red rises by column, unlit, so each pixel is k_a occlusion albedo.
The second set runs u the other way: the columns come out reversed."""

from __future__ import annotations

import numpy as np
import pytest

from lighthouse.exact.scene import reference_image
from lighthouse.scene import resolve, scene_from_text
from tests.mesh_builders import png_bytes, quad, write_gltf
from tests.render.test_material_maps import OCCLUSION, REDS, SCENE

MIRRORED = [[1, 0], [0, 0], [0, 1], [1, 1]]  # quad()'s corners with u reversed


def write(tmp_path, occlusion_set=1, emissive_set=None, transform=None, clamp=False):
    occlusion = {"index": 0, "texCoord": occlusion_set, "strength": 1.0}
    if transform is not None:
        occlusion["extensions"] = {"KHR_texture_transform": transform}
    material = {
        "pbrMetallicRoughness": {"baseColorFactor": [0.5, 0.25, 0.125, 1], "metallicFactor": 0.0},
        "occlusionTexture": occlusion,
        "doubleSided": True,
    }
    textures = [{"source": 0, "sampler": 0} if clamp else {"source": 0}]
    if emissive_set is not None:
        material["emissiveTexture"] = {"index": 1, "texCoord": emissive_set}
        material["emissiveFactor"] = [1, 1, 1]
        textures.append({"source": 1})
    mesh = {**quad(), "uvs2": MIRRORED, "material": 0}
    images = [png_bytes(OCCLUSION), png_bytes(np.full((4, 4, 3), 64, np.uint8))]
    samplers = [{"wrapS": 33071, "wrapT": 33071}] if clamp else []
    write_gltf(tmp_path / "m.gltf", [mesh], [{"mesh": 0}], [material], images=images, textures=textures,
               samplers=samplers)  # fmt: skip


def render(session, tmp_path, precision="fragment", space="world"):
    text = SCENE.format(lights="[]", model="phong", space=space, precision=precision, size=4)
    scene = resolve(scene_from_text(text, str(tmp_path / "s.yaml")))
    return scene, session.render(scene)[..., :3], reference_image(scene).rgba.reshape(4, 4, 4)[..., :3]


@pytest.mark.parametrize("space", ["world", "object"])
def test_an_occlusion_map_on_the_second_set_reads_it(session, tmp_path, space):
    write(tmp_path)
    scene, img, ref = render(session, tmp_path, space=space)
    [node] = scene.nodes
    assert node.second_maps == ("occlusion",) and not any("occlusion" in u for u in node.unused)
    occ = (REDS / 255.0)[:, ::-1]  # strength 1: the red itself, the columns reversed by the set
    want = 0.5 * occ[..., None] * np.array([0.5, 0.25, 0.125])
    np.testing.assert_allclose(img, want, atol=1e-7)
    np.testing.assert_allclose(ref, want, atol=1e-7)
    # On the first set the columns would run the other way: 0.0625 apart at the ends.
    assert np.abs(want - want[:, ::-1]).max() > 0.06


def test_a_second_set_beside_the_first_draws_each_map_at_its_own(session, tmp_path):
    """The emissive map on the first set, the occlusion map on the second."""
    write(tmp_path, emissive_set=0)
    scene, img, ref = render(session, tmp_path)
    [node] = scene.nodes
    assert node.second_maps == ("occlusion",)
    # measured: within 2.3e-4, the GPU's own sRGB table for the emissive texels
    np.testing.assert_allclose(img, ref, atol=1e-3)


def test_a_third_set_is_listed_not_drawn(tmp_path):
    """A map on the second set moved by its own transform and another on the second set plain are
    two pairs beyond the first: the second drawn, the third listed."""
    write(tmp_path, emissive_set=1, transform={"offset": [0.5, 0]})
    text = SCENE.format(lights="[]", model="phong", space="world", precision="fragment", size=4)
    [node] = resolve(scene_from_text(text, str(tmp_path / "s.yaml"))).nodes
    assert node.second_maps == ("occlusion",)
    assert "emissive map (its own texture coordinates)" in node.unused


def test_at_vertex_precision_the_second_set_is_read_at_the_vertices(session, tmp_path):
    """Clamped, so that the corners read the first and last columns' texels (0 and 255)."""
    write(tmp_path, clamp=True)
    _, img, _ = render(session, tmp_path, precision="vertex")
    write(tmp_path, occlusion_set=0, clamp=True)
    _, first, _ = render(session, tmp_path, precision="vertex")
    # Per vertex the corners' samples are interpolated: the sets give mirrored images.
    np.testing.assert_allclose(img, first[:, ::-1], atol=1e-6)
    assert np.abs(img - first).max() > 1e-3


def test_a_normal_map_on_a_second_set_is_listed_not_drawn():
    """Its tangent frame is the first set's: on another set its x and y would turn the wrong way."""
    from lighthouse.scene import gltf_read

    doc = {"textures": [{"source": 0}], "materials": [{"normalTexture": {"index": 0, "texCoord": 1}}]}
    m = gltf_read.material(doc, 0)
    assert m.maps == () and m.second_maps == () and "normal map (its own texture coordinates)" in m.unused
