"""Mirrored repeat (scene/samplers.py; glTF's MIRRORED_REPEAT) and a wrap per axis: drawn by the GPU
(the program folds the coordinate, lib/wrap.glsl) and the reference (GL's texel formula,
exact/textures.py), each against pixels worked out by hand. Before, a glTF sampler's mirrored
repeat was drawn as repeat and listed, and a wrapS unlike its wrapT drew both as either one."""

from __future__ import annotations

import numpy as np
import pytest
from PIL import Image

from lighthouse.exact.scene import reference_image
from lighthouse.frame.explain import explain
from lighthouse.scene import resolve, scene_from_text
from lighthouse.scene.samplers import WRAPS, axes, mirrored
from lighthouse.shaders.features import program_features, shadow_defines
from tests.handderived.hand import srgb_decode
from tests.mesh_builders import png_bytes, write_gltf

MIRROR, CLAMP = WRAPS["mirror"].gltf, WRAPS["clamp"].gltf
# 4 x 4 texels, each its own red (row r from the top, column c): 16 (4 r + c) + 8.
REDS = (16 * (4 * np.arange(4)[:, None] + np.arange(4)[None, :]) + 8).astype(np.uint8)
OCCLUSION = np.stack([REDS, np.zeros_like(REDS), np.zeros_like(REDS)], axis=2)
BASE = np.array([0.5, 0.25, 0.125])
# The occlusion scene: a square of 8 x 8 pixels filling an orthographic view, unlit, so each pixel
# is k_a x occlusion x base, the occlusion (strength 1) the map's red; its texture coordinates run
# over [0, 2] on both axes, a copy of the map's 4 texels over 4 pixels, so each pixel's centre is
# a texel's centre of the copy it falls in.
SCENE = """
camera: {{position: [0, 0, 2], target: [0, 0, 0], projection: orthographic, height: 1}}
lights: []
objects: [{{mesh: m.gltf, material: {{ka: 0.5}}}}]
shading: {{model: phong, space: {space}, precision: fragment}}
render: {{size: [8, 8]}}
"""


def write_occlusion(tmp_path, wrap_s: int, wrap_t: int, image=OCCLUSION, key="occlusionTexture"):
    quad = {
        "positions": [[-0.5, -0.5, 0], [0.5, -0.5, 0], [0.5, 0.5, 0], [-0.5, 0.5, 0]],
        "normals": [[0, 0, 1]] * 4,
        "uvs": [[0, 0], [2, 0], [2, 2], [0, 2]],
        "indices": [0, 1, 2, 0, 2, 3],
        "material": 0,
    }
    material = {
        "pbrMetallicRoughness": {"baseColorFactor": [*BASE, 1], "metallicFactor": 0.0},
        key: {"index": 0, "strength": 1.0} if key == "occlusionTexture" else {"index": 0},
        "doubleSided": True,
    }
    write_gltf(tmp_path / "m.gltf", [quad], [{"mesh": 0}], [material], images=[png_bytes(image)],
               textures=[{"source": 0, "sampler": 0}], samplers=[{"wrapS": wrap_s, "wrapT": wrap_t}])  # fmt: skip


def by_hand(column_texel, row_texel) -> np.ndarray:
    """(8, 8, 3) k_a occlusion base, pixel (i, j) reading texel (row_texel(i), column_texel(j))."""
    red = np.array([[REDS[row_texel(i), column_texel(j)] for j in range(8)] for i in range(8)]) / 255.0
    return 0.5 * red[..., None] * BASE


# Pixel column j's centre is at u = (j + 1/2) / 4, GL's texel coordinate u 4 - 1/2 = j: texel j of
# the first copy, and of the second mirrored, 7 - j (repeated, j - 4). Pixel row i (from the top)
# is at v = 2 - (i + 1/2) / 4, texel row (1 - v) 4 - 1/2 = i - 4: the rows of the upper copy are
# before the first texel row, held at row 0 by clamping.
MIRRORED_U = lambda j: j if j < 4 else 7 - j  # noqa: E731
REPEATED_U = lambda j: j % 4  # noqa: E731
CLAMPED_V = lambda i: max(i - 4, 0)  # noqa: E731


@pytest.mark.parametrize("space", ["world", "object"])
def test_a_gltf_mirrored_repeat_beside_a_clamp_reads_the_texels_gl_names(session, tmp_path, space):
    write_occlusion(tmp_path, MIRROR, CLAMP)
    scene = resolve(scene_from_text(SCENE.format(space=space), str(tmp_path / "s.yaml")))
    [node] = scene.nodes
    [(kind, _, wrap)] = node.maps
    assert (kind, wrap.wrap) == ("occlusion", ("mirror", "clamp"))
    assert not any("mirror" in u for u in node.unused)  # drawn, so not listed
    want = by_hand(MIRRORED_U, CLAMPED_V)
    np.testing.assert_allclose(session.render(scene)[..., :3], want, atol=1e-7)
    np.testing.assert_allclose(reference_image(scene).rgba.reshape(8, 8, 4)[..., :3], want, atol=1e-9)
    # Repeated, the second copy's columns run the other way: up to 0.047 apart (the ends' reds).
    assert np.abs(want - by_hand(REPEATED_U, CLAMPED_V)).max() > 0.04


def test_repeat_on_one_axis_and_clamp_on_the_other_are_each_their_own(session, tmp_path):
    """Before, a clamp on either axis clamped both."""
    write_occlusion(tmp_path, 10497, CLAMP)
    scene = resolve(scene_from_text(SCENE.format(space="world"), str(tmp_path / "s.yaml")))
    assert scene.nodes[0].maps[0][2].wrap == ("repeat", "clamp")
    want = by_hand(REPEATED_U, CLAMPED_V)
    np.testing.assert_allclose(session.render(scene)[..., :3], want, atol=1e-7)
    np.testing.assert_allclose(reference_image(scene).rgba.reshape(8, 8, 4)[..., :3], want, atol=1e-9)


# The albedo map, by the scene's key, on an OBJ quad whose coordinates run over [-1, 2] in u and v
# (three copies a side), seen from above filling 96 x 96 pixels: each copy 32 pixels, an 8 x 8
# texture magnified 4 times (the full-resolution level, as the reference reads it).
ALBEDO_SCENE = """
camera: {{position: [0, 5, 0.0001], target: [0, 0, 0], up: [0, 0, -1], projection: orthographic, height: 2}}
lights: [{{type: directional, direction: [0, -1, 0]}}]
objects: [{{mesh: quad.obj, material: {{color: [1, 1, 1], ka: 0, kd: 1, albedo_map: t.png, albedo_wrap: {wrap}}}}}]
shading: {{model: lambert, space: {space}, precision: {precision}}}
render: {{size: [96, 96], background: [0, 0, 0, 0]}}
"""


@pytest.fixture()
def albedo_folder(tmp_path):
    rgba = np.random.default_rng(1).integers(0, 256, (8, 8, 4)).astype(np.uint8)
    rgba[..., 3] = 255
    Image.fromarray(rgba).save(tmp_path / "t.png")
    (tmp_path / "quad.obj").write_text(
        "v -1 0 1\nv 1 0 1\nv 1 0 -1\nv -1 0 -1\nvt -1 -1\nvt 2 -1\nvt 2 2\nvt -1 2\n"
        "vn 0 1 0\nf 1/1/1 2/2/1 3/3/1\nf 1/1/1 3/3/1 4/4/1\n"
    )
    return tmp_path


def albedo_render(session, folder, wrap, space="world", precision="fragment"):
    text = ALBEDO_SCENE.format(wrap=wrap, space=space, precision=precision)
    scene = resolve(scene_from_text(text, str(folder / "s.yaml")))
    return scene, session.render(scene)[..., :3], reference_image(scene).rgba.reshape(96, 96, 4)[..., :3]


@pytest.mark.parametrize(
    ("space", "precision"), [("world", "fragment"), ("eye", "fragment"), ("screen", "fragment")]
)
def test_each_mirrored_copy_is_its_neighbour_turned_over(session, albedo_folder, space, precision):
    """The image's columns run with u: the third copy (u in [1, 2], columns 64 to 95) is the second
    (columns 32 to 63) read backwards, the first (u in [-1, 0]) too; so for the rows with v."""
    _, img, ref = albedo_render(session, albedo_folder, "mirror", space, precision)
    middle = img[32:64, 32:64]
    np.testing.assert_allclose(img[32:64, 64:96], middle[:, ::-1], atol=2e-6)
    np.testing.assert_allclose(img[32:64, 0:32], middle[:, ::-1], atol=2e-6)
    np.testing.assert_allclose(img[0:32, 32:64], middle[::-1], atol=2e-6)
    # measured: within 1.2e-3 of the reference, the GPU's 8-bit filtering of sRGB texels
    np.testing.assert_allclose(img, ref, atol=2e-3)
    _, repeated, _ = albedo_render(session, albedo_folder, "repeat", space, precision)
    # repeated, each copy the one before (and the copies' edges filtered across into each other)
    np.testing.assert_allclose(repeated[32:64, 64:96], repeated[32:64, 32:64], atol=2e-6)
    assert np.abs(repeated[32:64, 64:96] - repeated[32:64, 32:64][:, ::-1]).max() > 0.1


def test_at_vertex_precision_each_corner_reads_its_folded_texel(session, albedo_folder):
    """Gouraud: the map is read at the four corners, their coordinates (-1, -1), (2, -1), (2, 2)
    and (-1, 2) folded to (1, 1), (0, 1), (0, 0) and (1, 0): the corner texels of the map (top row
    at v = 1), the pixels between interpolated in each triangle (orthographic: linearly)."""
    _, img, _ = albedo_render(session, albedo_folder, "mirror", precision="vertex")
    texels = srgb_decode(np.asarray(Image.open(albedo_folder / "t.png"))[..., :3].astype(float))
    # The OBJ's corners in (x, z) (the image's column and row, the camera's up -z) and their texels.
    corners = np.array([[-1, 1], [1, 1], [1, -1], [-1, -1]], float)
    colours = np.array([texels[0, 7], texels[0, 0], texels[7, 0], texels[7, 7]])
    c = (np.arange(96) + 0.5) / 48 - 1
    x, z = np.meshgrid(c, c)
    want = np.zeros((96, 96, 3))
    for tri, inside in (((0, 1, 2), x + z >= 0), ((0, 2, 3), x + z < 0)):
        a, b, d = corners[list(tri)]
        m = np.array([b - a, d - a]).T
        s, t = np.linalg.solve(m, np.stack([x - a[0], z - a[1]]).reshape(2, -1)).reshape(2, 96, 96)
        value = (1 - s - t)[..., None] * colours[tri[0]] + s[..., None] * colours[tri[1]]
        value += t[..., None] * colours[tri[2]]
        want[inside] = value[inside]
    # measured: within 1.1e-3 (the GPU's 8-bit sRGB decode); repeated, the corners blend the
    # opposite edges' texels instead (0.7 away at the ends)
    np.testing.assert_allclose(img, want, atol=2e-3)


def test_a_pair_mirrors_u_and_clamps_v(session, albedo_folder):
    scene, img, ref = albedo_render(session, albedo_folder, "[mirror, clamp]")
    assert axes(scene.nodes[0].material.albedo_wrap) == ("mirror", "clamp")
    np.testing.assert_allclose(img, ref, atol=2e-3)  # measured 1.2e-3, as above
    middle = img[32:64, 32:64]
    np.testing.assert_allclose(img[32:64, 64:96], middle[:, ::-1], atol=2e-6)
    # v past 1 (the top copy, rows 0 to 31): the map's top row held, every row the same
    top = img[0:30, 32:64]
    np.testing.assert_allclose(top, np.broadcast_to(top[:1], top.shape), atol=2e-6)


def test_a_mirrored_map_minified_reads_the_levels_of_the_unfolded_coordinate(session, tmp_path):
    """Mirroring a 16 x 16 map on both axes is repeating the 32 x 32 map of it and its mirror
    images at half the coordinates: the same texels at every mip level. Minified (ten copies over
    48 pixels, 3.3 texels a pixel, so folds fall inside the GPU's 2 x 2 pixel quads), the two agree
    at the folds too, where the folded coordinate's own derivatives would pick a sharper level (its
    slope turns back there): texture() at the folded coordinate was measured 0.28 away."""
    tile = np.random.default_rng(2).integers(0, 256, (16, 16, 3)).astype(np.uint8)
    # u: the tile, then its mirror; v runs up from the bottom row, so the tile is the lower half.
    lower = np.concatenate([tile, tile[:, ::-1]], axis=1)
    unfolded = np.concatenate([lower[::-1], lower], axis=0)
    Image.fromarray(tile).save(tmp_path / "tile.png")
    Image.fromarray(unfolded).save(tmp_path / "unfolded.png")
    for name, n in (("ten", 10), ("five", 5)):
        (tmp_path / f"{name}.obj").write_text(
            f"v -1 0 1\nv 1 0 1\nv 1 0 -1\nv -1 0 -1\nvt 0 0\nvt {n} 0\nvt {n} {n}\nvt 0 {n}\n"
            "vn 0 1 0\nf 1/1/1 2/2/1 3/3/1\nf 1/1/1 3/3/1 4/4/1\n"
        )
    images = {}
    for mesh, image, wrap in (("ten", "tile", "mirror"), ("five", "unfolded", "repeat")):
        text = ALBEDO_SCENE.format(wrap=wrap, space="world", precision="fragment")
        text = text.replace("quad.obj", f"{mesh}.obj").replace("t.png", f"{image}.png")
        text = text.replace("[96, 96]", "[48, 48]")
        images[mesh] = session.render(resolve(scene_from_text(text, str(tmp_path / "s.yaml"))))[..., :3]
    # measured: within 6e-8, the same texels and weights
    np.testing.assert_allclose(images["ten"], images["five"], atol=1e-5)


def test_the_defines_name_only_the_mirrored_axes(session, albedo_folder):
    scene, _, _ = albedo_render(session, albedo_folder, "[clamp, mirror]", space="screen")
    features = program_features(scene, scene.nodes[0])
    assert features.defines()["USE_ALBEDO_MAP_MIRROR"] == "bvec2(false, true)"
    assert features.geometry_defines()["USE_ALBEDO_MAP_MIRROR"] == "bvec2(false, true)"  # the surface's
    assert "USE_ALBEDO_MAP_MIRROR" not in features.lighting_defines()
    plain, _, _ = albedo_render(session, albedo_folder, "[repeat, clamp]")
    assert not any("MIRROR" in k for k in program_features(plain, plain.nodes[0]).defines())
    assert mirrored("repeat") is None and mirrored(["clamp", "mirror"]) == (False, True)
    assert shadow_defines(False, True, True, (True, False))["USE_ALBEDO_MAP_MIRROR"] == "bvec2(true, false)"
    assert "USE_ALBEDO_MAP_MIRROR" not in shadow_defines(False, True, True, None)


CUT_SCENE = """
camera: {{position: [0, 6, 0.001], target: [0, 0, 0], projection: orthographic, height: 4}}
lights: [{{type: directional, direction: [1, -1, 0], shadow: true}}]
objects:
  - {{mesh: wide.obj, translate: [0, 0.5, 0], material: {{color: [1, 0, 0], albedo_map: cut.png,
      alpha_mode: mask, albedo_wrap: {wrap}}}}}
  - {{mesh: plane, scale: 2, material: {{color: [0, 0, 1]}}}}
shading: {{model: lambert, space: {space}}}
render: {{size: [64, 64], background: [0, 0, 0, 0]}}
"""


@pytest.mark.parametrize("space", ["world", "screen"])
def test_a_mirrored_cut_out_is_cut_and_casts_where_its_mirror_says(session, tmp_path, space):
    """A square whose u runs over [0, 2] (x from -1 to 1), its map transparent where u < 1/2: with
    mirror also where u > 3/2 (x > 1/2), with repeat where u in [1, 3/2] (x in [0, 1/2]). The
    light leans so the square's shadow falls 0.5 further in x: the floor at x = 1.25 is under the
    square's x = 0.75, cut when mirrored, kept when repeated; through a hole at x = 0.25 or 0.75
    the floor is in the shadow of the square's x = -0.25 or 0.25, kept either way."""
    rgba = np.zeros((8, 8, 4), np.uint8)
    rgba[..., :3], rgba[:, 4:, 3] = 255, 255
    Image.fromarray(rgba, "RGBA").save(tmp_path / "cut.png")
    (tmp_path / "wide.obj").write_text(
        "v -1 0 1\nv 1 0 1\nv 1 0 -1\nv -1 0 -1\nvt 0 0\nvt 2 0\nvt 2 1\nvt 0 1\n"
        "vn 0 1 0\nf 1/1/1 2/2/1 3/3/1\nf 1/1/1 3/3/1 4/4/1\n"
    )

    def pixel(x, z):
        return int((z + 2) / 4 * 64), int((x + 2) / 4 * 64)

    lit_floor, red, dark = [0, 0, 1 / np.sqrt(2)], [1 / np.sqrt(2), 0, 0], [0, 0, 0]  # colour x N.L
    for wrap, at_quarter, at_three_quarters, shadow in (
        ("mirror", red, dark, lit_floor),
        ("repeat", dark, red, dark),
    ):
        scene = resolve(scene_from_text(CUT_SCENE.format(wrap=wrap, space=space), str(tmp_path / "s.yaml")))
        image = session.render(scene)[..., :3]
        # measured: within 1.1e-5 (the light's direction normalised in float32)
        np.testing.assert_allclose(image[pixel(0.25, 0)], at_quarter, atol=3e-5)
        np.testing.assert_allclose(image[pixel(0.75, 0)], at_three_quarters, atol=3e-5)
        np.testing.assert_allclose(image[pixel(1.25, 0)], shadow, atol=3e-5)
        ref = reference_image(scene).rgba[..., :3]
        np.testing.assert_allclose(ref[pixel(1.25, 0)], shadow, atol=1e-9)


def test_explain_says_a_mirrored_map(tmp_path):
    write_occlusion(tmp_path, MIRROR, CLAMP)
    scene = resolve(scene_from_text(SCENE.format(space="world"), str(tmp_path / "s.yaml")))
    text = "\n".join(explain(scene))
    assert "mirrored-repeat" not in text


@pytest.mark.parametrize("space", ["world", "screen"])
def test_a_mirrored_normal_map_turns_each_pixel_by_its_folded_texel(session, tmp_path, space):
    """The normal map's columns each their own tangent-space normal, on the 8 x 8 quad of [0, 2]
    coordinates: the second copy's columns come in reverse. The quad's frame is (+x, +y, +z) (the
    coordinates only stretched), so a pixel's normal is its texel's m."""
    from tests.render.test_normal_maps import L

    columns = np.array([(200, 90, 220), (60, 160, 230), (128, 128, 255), (230, 200, 180)], np.uint8)
    normal_map = np.broadcast_to(columns[None], (4, 4, 3)).copy()
    write_occlusion(tmp_path, MIRROR, MIRROR, image=normal_map, key="normalTexture")
    text = SCENE.format(space=space).replace(
        "lights: []", "lights: [{type: directional, direction: [-2, 1, -2]}]"
    )
    text = text.replace("ka: 0.5", "ka: 0").replace("phong", "lambert")
    scene = resolve(scene_from_text(text, str(tmp_path / "s.yaml")))
    assert [(k, s.wrap) for k, _, s in scene.nodes[0].maps] == [("normal", ("mirror", "mirror"))]
    m = 2.0 * columns / 255.0 - 1.0
    lit = BASE * np.maximum(0.0, (m @ L) / np.linalg.norm(m, axis=1))[:, None]  # (column, rgb)
    want = np.broadcast_to(lit[[MIRRORED_U(j) for j in range(8)]][None], (8, 8, 3))
    # measured: within 1e-7 forward, 1.1e-5 through screen space's stored normal (this layout's)
    atol = 3e-5 if space == "screen" else 2e-7
    np.testing.assert_allclose(session.render(scene)[..., :3], want, atol=atol)
    np.testing.assert_allclose(reference_image(scene).rgba.reshape(8, 8, 4)[..., :3], want, atol=1e-7)
    assert np.abs(want - lit[[REPEATED_U(j) for j in range(8)]][None]).max() > 0.1
