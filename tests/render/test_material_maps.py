"""A glTF material's occlusion and emissive maps (lighthouse/scene/material_maps.py), drawn in the
forward pass and in the reference: occlusion scales the ambient term alone by 1 + strength (R - 1)
(glTF 2.0, 3.9.4), the emissive map (sRGB) scales the emissive factor, added after lighting.
Before, both were listed as unused and dropped.

Worked by hand: a quad filling an orthographic view of 4 x 4 pixels, with 4 x 4 maps, so that each
pixel's centre is a texel's centre and bilinear filtering returns that texel. Without lights, the
colour is k_a occlusion albedo + emissive texel, each term known."""

from __future__ import annotations

import numpy as np
import pytest

from lighthouse.exact.scene import reference_image
from lighthouse.scene import resolve, scene_from_text
from tests.handderived.hand import srgb_decode
from tests.mesh_builders import png_bytes, quad, write_gltf

REDS = np.array([[0, 64, 128, 255]] * 4, dtype=np.uint8)  # occlusion's R: the columns 0 to 255
OCCLUSION = np.stack([REDS, np.zeros_like(REDS), np.zeros_like(REDS)], axis=2)
EMISSIVE = np.zeros((4, 4, 3), dtype=np.uint8)
EMISSIVE[:2] = (200, 100, 50)  # the top two rows glow, the bottom two do not

SCENE = """
camera: {{position: [0, 0, 2], target: [0, 0, 0], projection: orthographic, height: 1}}
lights: {lights}
objects: [{{mesh: m.gltf, material: {{ka: 0.5}}}}]
shading: {{model: {model}, space: {space}, precision: {precision}}}
render: {{size: [{size}, {size}]}}
"""


def write(tmp_path, strength=0.5, emissive=(0.5, 1.0, 0.75), occlusion=True, glow=True):
    material = {
        "pbrMetallicRoughness": {"baseColorFactor": [0.5, 0.25, 0.125, 1], "metallicFactor": 0.0},
        "emissiveFactor": list(emissive),
        "doubleSided": True,
    }
    images, textures = [], []
    if occlusion:
        material["occlusionTexture"] = {"index": len(textures), "strength": strength}
        textures.append({"source": len(images)})
        images.append(png_bytes(OCCLUSION))
    if glow:
        material["emissiveTexture"] = {"index": len(textures)}
        textures.append({"source": len(images)})
        images.append(png_bytes(EMISSIVE))
    write_gltf(tmp_path / "m.gltf", [{**quad(), "material": 0}], [{"mesh": 0}], [material], images=images,
               textures=textures)  # fmt: skip


def render(session, tmp_path, lights="[]", model="phong", space="world", precision="fragment", size=4):
    text = SCENE.format(lights=lights, model=model, space=space, precision=precision, size=size)
    scene = resolve(scene_from_text(text, str(tmp_path / "s.yaml")))
    return scene, session.render(scene)[..., :3], reference_image(scene).rgba.reshape(size, size, 4)[..., :3]


@pytest.mark.parametrize("model", ["phong", "physical"])
def test_unlit_the_colour_is_the_occluded_ambient_plus_the_emission(session, tmp_path, model):
    write(tmp_path)
    _, img, ref = render(session, tmp_path, model=model)
    occ = 1.0 + 0.5 * (REDS / 255.0 - 1.0)  # strength 0.5
    albedo = np.array([0.5, 0.25, 0.125])  # physical's c_diff too: metallic 0
    want = 0.5 * occ[..., None] * albedo + srgb_decode(EMISSIVE) * [0.5, 1.0, 0.75]
    np.testing.assert_allclose(ref, want, atol=2e-8)  # its image is float32: measured 5.8e-9
    # The GPU decodes the sRGB emissive texels by its own table: measured within 8.6e-4 (0.2 of an
    # 8-bit step) where they glow; the occlusion (linear data) and the rest within 3.7e-9.
    np.testing.assert_allclose(img[2:], want[2:], atol=1.2e-8)
    np.testing.assert_allclose(img[:2], want[:2], atol=2.6e-3)


def test_occlusion_leaves_the_lights_terms_alone(session, tmp_path):
    """Lit, the difference between the maps' image and one without them is the ambient's loss and
    the emission alone: the diffuse and specular terms are the same (the reference agrees)."""
    lights = "[{type: directional, direction: [0, 0, -1]}]"
    write(tmp_path)
    _, img, ref = render(session, tmp_path, lights=lights)
    write(tmp_path, occlusion=False, glow=False, emissive=(0, 0, 0))
    _, plain, plain_ref = render(session, tmp_path, lights=lights)
    occ = 1.0 + 0.5 * (REDS / 255.0 - 1.0)
    ambient = 0.5 * np.array([0.5, 0.25, 0.125])
    want = plain + ambient * (occ[..., None] - 1.0) + srgb_decode(EMISSIVE) * [0.5, 1.0, 0.75]
    # measured: 3.7e-9 where nothing glows, 8.6e-4 where the GPU's table decodes the glow; the
    # reference's difference within 3.1e-8 of the same (its images are float32)
    np.testing.assert_allclose(img[2:], want[2:], atol=1.2e-8)
    np.testing.assert_allclose(img[:2], want[:2], atol=2.6e-3)
    np.testing.assert_allclose(ref, plain_ref + (want - plain), atol=1e-7)


@pytest.mark.parametrize(
    ("space", "precision"), [("world", "vertex"), ("eye", "face"), ("object", "fragment")]
)
def test_every_forward_space_and_precision_reads_the_maps(session, tmp_path, space, precision):
    """At a larger size the maps are sampled between texel centres too: the renderer's bilinear
    (and mipmapped) sampling against the reference's own. Per-vertex reads them at the 4 corners."""
    lights = "[{type: point, position: [0.3, 0.2, 1]}]"
    write(tmp_path)
    _, img, ref = render(session, tmp_path, lights=lights, space=space, precision=precision, size=32)
    write(tmp_path, occlusion=False, glow=False, emissive=(0, 0, 0))
    _, plain, _ = render(session, tmp_path, lights=lights, space=space, precision=precision, size=32)
    # The maps change the image by up to 0.284 (the reference's 0.285); per vertex, the corners'
    # samples (each a blend across the repeat: half-glowing) interpolated, 0.082.
    assert np.abs(img - plain).max() > (0.05 if precision == "vertex" else 0.25)
    if precision != "vertex":  # measured: RMSE 3.8e-4 against the reference
        assert np.sqrt(np.mean((img - ref) ** 2)) < 1.2e-3


def test_screen_space_lists_the_maps_as_not_drawn(tmp_path):
    write(tmp_path)
    text = SCENE.format(lights="[]", model="phong", space="screen", precision="fragment", size=4)
    [node] = resolve(scene_from_text(text, str(tmp_path / "s.yaml"))).nodes
    assert node.maps == () and {
        "occlusion map (not drawn in screen space)",
        "emissive map (not drawn in screen space)",
    } <= set(node.unused)


def test_a_map_on_a_texture_coordinate_set_the_mesh_lacks_is_listed_not_drawn(tmp_path):
    """texCoord 1 on a quad with TEXCOORD_0 alone (a second set is drawn where the mesh has it:
    tests/render/test_second_uv_set.py)."""
    write(tmp_path)
    path = tmp_path / "m.gltf"
    path.write_text(path.read_text().replace('"strength": 0.5', '"strength": 0.5, "texCoord": 1'))
    text = SCENE.format(lights="[]", model="phong", space="world", precision="fragment", size=4)
    [node] = resolve(scene_from_text(text, str(tmp_path / "s.yaml"))).nodes
    assert [k for k, _, _ in node.maps] == ["emissive"]
    assert "occlusion map (no texcoords)" in node.unused


METAL = np.array([[0, 85, 170, 255]] * 4, dtype=np.uint8)  # B: metalness by column
ROUGH = np.array([[255] * 4, [212] * 4, [170] * 4, [128] * 4], dtype=np.uint8)  # G: roughness by row
METAL_ROUGH = np.stack([np.zeros_like(METAL), ROUGH, METAL], axis=2)

HEAD_ON = """
camera: {position: [0, 0, 2], target: [0, 0, 0], projection: orthographic, height: 1}
lights: [{type: directional, direction: [0, 0, -1]}]
objects: [{mesh: m.gltf, material: {ka: 0.5}}]
shading: {model: %s, space: %s}
render: {size: [4, 4]}
"""


def write_metal_rough(tmp_path):
    material = {
        "pbrMetallicRoughness": {
            "baseColorFactor": [0.5, 0.25, 0.125, 1],
            "metallicFactor": 1.0,
            "roughnessFactor": 1.0,
            "metallicRoughnessTexture": {"index": 0},
        },
        "doubleSided": True,
    }
    write_gltf(tmp_path / "m.gltf", [{**quad(), "material": 0}], [{"mesh": 0}], [material],
               images=[png_bytes(METAL_ROUGH)], textures=[{"source": 0}])  # fmt: skip


def test_the_metallic_roughness_map_head_on_by_hand(session, tmp_path):
    """Head-on (N = V = L: H = N, F = F0, D = 1 / (pi alpha^2), Vis = 1/4) each texel's metalness m
    and roughness r give f N.L = (1 - F0) c_diff / pi + F0 / (4 pi alpha^2), alpha = r^2, c_diff =
    albedo (1 - m), F0 = 0.04 (1 - m) + albedo m; plus the ambient k_a c_diff."""
    write_metal_rough(tmp_path)
    scene = resolve(scene_from_text(HEAD_ON % ("physical", "world"), str(tmp_path / "s.yaml")))
    img, ref = session.render(scene)[..., :3], reference_image(scene).rgba.reshape(4, 4, 4)[..., :3]
    m, r = (METAL / 255.0)[..., None], (ROUGH / 255.0)[..., None]
    albedo = np.array([0.5, 0.25, 0.125])
    c_diff, f0, a2 = albedo * (1 - m), 0.04 * (1 - m) + albedo * m, (r * r) ** 2
    want = (1 - f0) * c_diff / np.pi + f0 / (4 * np.pi * a2) + 0.5 * c_diff
    np.testing.assert_allclose(ref, want, rtol=1.5e-7)  # measured: 4.9e-8 (its image is float32)
    np.testing.assert_allclose(img, want, rtol=1.1e-6)  # measured: 3.6e-7


def test_the_metallic_roughness_map_is_the_physical_models_alone(tmp_path):
    write_metal_rough(tmp_path)
    for model, drawn in (("physical", True), ("blinn-phong", False)):
        [node] = resolve(scene_from_text(HEAD_ON % (model, "world"), str(tmp_path / "s.yaml"))).nodes
        assert [k for k, _, _ in node.maps] == (["metallic-roughness"] if drawn else [])
        assert ("metallic-roughness texture" in node.unused) is not drawn
