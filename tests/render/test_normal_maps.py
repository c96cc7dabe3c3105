"""A glTF material's normal map (glTF 2.0, 3.9.3), drawn per fragment in the forward pass and in
screen space's geometry pass, and in the reference: the texel t gives m = (2 t - 1) with x and y
times normalTexture.scale, in the frame (T, B, N) of the mesh, B = w cross(N, T) (3.7.2.1), the
file's TANGENT or generated ones (scene/tangents.py). Before, it was listed as unused and dropped.

Worked by hand: a quad filling an orthographic view of 4 x 4 pixels, lit by one directional light
from L = (2, -1, 2) / 3 under the Lambert model, so each pixel is albedo max(0, n . L), n the
unit normal the map's constant texel makes in the frame the test names."""

from __future__ import annotations

import numpy as np
import pytest

from lighthouse.exact.scene import reference_image
from lighthouse.scene import resolve, scene_from_text
from tests.mesh_builders import png_bytes, quad, write_gltf

TEXEL = (200, 90, 220)  # m = (0.569, -0.294, 0.725): x and y of opposite signs, neither zero
M = 2.0 * np.array(TEXEL) / 255.0 - 1.0
L = np.array([2.0, -1.0, 2.0]) / 3.0
ALBEDO = 0.5

SCENE = """
camera: {{position: [0, 0, {eye}], target: [0, 0, 0], projection: orthographic, height: 1}}
lights: {lights}
objects: [{{mesh: m.gltf{place}, material: {{ka: 0.0}}}}]
shading: {{model: {model}, space: {space}, precision: {precision}}}
render: {{size: [{size}, {size}]}}
"""


def write(tmp_path, image=None, scale=None, tangents=None, uvs=None, normals=True, mapped=True, node=None):
    texture = np.broadcast_to(np.asarray(TEXEL, np.uint8), (4, 4, 3)) if image is None else image
    info = {"index": 0} if scale is None else {"index": 0, "scale": scale}
    material = {
        "pbrMetallicRoughness": {"baseColorFactor": [ALBEDO] * 3 + [1], "metallicFactor": 0.0},
        "doubleSided": True,
        **({"normalTexture": info} if mapped else {}),
    }
    mesh = {**quad(), "material": 0}
    if tangents is not None:
        mesh["tangents"] = [tangents] * 4
    if uvs is not None:
        mesh["uvs"] = uvs
    if not normals:
        mesh["normals"] = None
    write_gltf(tmp_path / "m.gltf", [mesh], [{"mesh": 0, **(node or {})}], [material], images=[png_bytes(texture)],
               textures=[{"source": 0}])  # fmt: skip


def render(session, tmp_path, space="world", precision="fragment", place="", eye=2, size=4, model="lambert",
           lights="[{type: directional, direction: [-2, 1, -2]}]"):  # fmt: skip
    text = SCENE.format(
        lights=lights, model=model, space=space, precision=precision, size=size, place=place, eye=eye
    )
    scene = resolve(scene_from_text(text, str(tmp_path / "s.yaml")))
    img = session.render(scene)[..., :3]
    return scene, img, reference_image(scene).rgba.reshape(size, size, 4)[..., :3]


def lambert(normal) -> float:
    n = np.asarray(normal, dtype=np.float64)
    return ALBEDO * max(0.0, float(n @ L) / np.linalg.norm(n))


@pytest.mark.parametrize("space", ["object", "world", "eye", "screen"])
def test_a_constant_map_turns_the_normal_as_its_texel_says(session, tmp_path, space):
    """The quad's frame is (+x, +y, +z): the normal is m itself. Without the map it would be +z:
    0.289 here against the map's 0.407."""
    write(tmp_path)
    scene, img, ref = render(session, tmp_path, space)
    assert [k for k, _, _ in scene.nodes[0].maps] == ["normal"]
    want = lambert(M)
    # measured: within 3.6e-8 of the formula in the forward spaces, 9.3e-7 in screen space (the
    # geometry buffer's stored normal); the reference within 6.4e-9 (its image is float32)
    np.testing.assert_allclose(img, want, atol=3e-6 if space == "screen" else 1e-7)
    np.testing.assert_allclose(ref, want, atol=1e-7)
    assert abs(want - lambert([0, 0, 1])) > 0.1


def test_the_scale_multiplies_the_maps_x_and_y(session, tmp_path):
    write(tmp_path, scale=0.5)
    _, img, ref = render(session, tmp_path)
    want = lambert(M * [0.5, 0.5, 1.0])
    np.testing.assert_allclose(img, want, atol=1e-7)
    np.testing.assert_allclose(ref, want, atol=1e-7)
    assert abs(want - lambert(M)) > 0.03


@pytest.mark.parametrize(
    ("tangent", "normal"),
    [
        ((0, 1, 0, 1), (-M[1], M[0], M[2])),  # T = +y, B = z x y = -x
        ((1, 0, 0, -1), (M[0], -M[1], M[2])),  # T = +x, B = -(z x x) = -y
        ((0, -1, 0, -1), (-M[1], -M[0], M[2])),  # T = -y, B = -(z x -y) = -x
    ],
)
def test_the_files_tangents_set_the_frame(session, tmp_path, tangent, normal):
    write(tmp_path, tangents=list(tangent))
    scene, img, ref = render(session, tmp_path)
    np.testing.assert_array_equal(scene.nodes[0].mesh.tangents, [tangent] * 4)  # read as written
    np.testing.assert_allclose(img, lambert(normal), atol=1e-7)
    np.testing.assert_allclose(ref, lambert(normal), atol=1e-7)
    assert abs(lambert(normal) - lambert(M)) > 0.01


@pytest.mark.parametrize(
    ("uvs", "normal"),
    [
        ([[0, 1], [0, 0], [1, 0], [1, 1]], (-M[1], M[0], M[2])),  # u up the quad: T = +y, w = +1
        ([[1, 0], [0, 0], [0, 1], [1, 1]], (-M[0], M[1], M[2])),  # u mirrored: T = -x, w = -1
    ],
)
def test_generated_tangents_follow_the_texture_coordinates(session, tmp_path, uvs, normal):
    write(tmp_path, uvs=uvs)
    _, img, ref = render(session, tmp_path)
    np.testing.assert_allclose(img, lambert(normal), atol=1e-7)
    np.testing.assert_allclose(ref, lambert(normal), atol=1e-7)


def test_tangents_without_normals_are_ignored_as_the_spec_says(session, tmp_path):
    """3.7.2.1: without NORMAL, flat normals, and "the provided tangents MUST be ignored": the
    frame is generated from the texture coordinates (T = +x), not the file's T = +y."""
    write(tmp_path, tangents=[0, 1, 0, 1], normals=False)
    scene, img, _ = render(session, tmp_path)
    np.testing.assert_allclose(scene.nodes[0].mesh.tangents, [[1, 0, 0, 1]] * 4, atol=1e-7)
    np.testing.assert_allclose(img, lambert(M), atol=1e-7)


@pytest.mark.parametrize(
    ("node", "place", "normal"),
    [
        ({"scale": [-1, 1, 1]}, "", (-M[0], M[1], M[2])),  # the file's mirror: x flips
        (None, ", scale: [2, 1, 1]", (M[0] / 2, M[1], M[2])),  # stretched along x: it leans less so
    ],
)
@pytest.mark.parametrize("space", ["world", "eye", "screen"])
def test_the_mapped_normal_is_moved_as_any_normal_is(session, tmp_path, space, node, place, normal):
    """The map gives the normal in the object's frame; the object's matrix (a glTF node's mirror,
    the scene's stretch) moves it by its inverse transpose, as it moves the surface."""
    write(tmp_path, node=node)
    _, img, ref = render(session, tmp_path, space, place=place)
    # measured: within 1.7e-8 in world and eye space, 2.2e-6 in screen space; the reference 1.2e-8
    np.testing.assert_allclose(img, lambert(normal), atol=3e-6 if space == "screen" else 2e-7)
    np.testing.assert_allclose(ref, lambert(normal), atol=1e-7)


def test_a_two_sided_back_face_turns_the_mapped_normal_around(session, tmp_path):
    """Seen from behind (the eye at z = -2, the light behind the quad too), the back face's normal
    is the mapped normal reversed, as the Sample Viewer reverses the whole frame there."""
    write(tmp_path)
    lights = "[{type: directional, direction: [-1, -1, 1]}]"  # toward the quad's back: L = (1, 1, -1)
    _, img, ref = render(session, tmp_path, eye=-2, lights=lights)
    n = -M / np.linalg.norm(M)
    want = ALBEDO * max(0.0, float(n @ (np.array([1, 1, -1]) / np.sqrt(3))))
    np.testing.assert_allclose(img, want, atol=1e-7)
    np.testing.assert_allclose(ref, want, atol=1e-7)
    assert want > 0.1


def bumps(n: int) -> np.ndarray:
    """A map of ridges along u: the normal leans +-0.6 in x as sin 2 pi u (4 periods), 8-bit."""
    u = (np.arange(n) + 0.5) / n
    x = 0.6 * np.sin(2 * np.pi * 4 * u)
    m = np.stack(np.broadcast_arrays(x[None, :], 0.0, np.sqrt(1 - x[None, :] ** 2)), axis=-1)
    return np.round((m * 0.5 + 0.5) * 255).astype(np.uint8).repeat(n, axis=0).reshape(n, n, 3)


@pytest.mark.parametrize("space", ["world", "screen"])
def test_a_bumpy_map_matches_the_reference_between_texels(session, tmp_path, space):
    """A 32 x 32 map of ridges drawn at 64 x 64 pixels under a point light and Phong's specular:
    the renderer's bilinear filtering against the reference's own, pixel centres between texels."""
    write(tmp_path, image=bumps(32))
    lights = "[{type: point, position: [0.6, 0.3, 1.0]}]"
    _, img, ref = render(session, tmp_path, space, size=64, model="phong", lights=lights)
    write(tmp_path, mapped=False)
    _, flat, _ = render(session, tmp_path, space, size=64, model="phong", lights=lights)
    # The ridges change the image by up to 0.43. The map is stored 16-bit (material_maps.py:
    # wide), filtered in float: the renderer is within RMSE 5.8e-7, at most 7.3e-6, of the
    # reference (measured); stored 8-bit, llvmpipe's 8-bit filtering made them 1.9e-3 and 1.1e-2.
    assert np.abs(img - flat).max() > 0.3
    # Screen space stores the mapped normal in the geometry buffer: RMSE 1.5e-5, at most 8.0e-5.
    rmse, worst = (2e-6, 3e-5) if space == "world" else (4e-5, 2e-4)
    assert np.sqrt(np.mean((img - ref) ** 2)) < rmse
    assert np.abs(img - ref).max() < worst


@pytest.mark.parametrize("precision", ["vertex", "face"])
def test_vertex_and_face_precision_list_the_map_as_not_drawn(session, tmp_path, precision):
    """One normal a vertex or a face: a texel-sized bump has no meaning there. The map is listed
    (--explain says so) and the image is the one without it."""
    write(tmp_path)
    scene, img, ref = render(session, tmp_path, precision=precision)
    node = scene.nodes[0]
    assert node.maps == ()
    assert f"normal map (drawn per fragment only, not at {precision} precision)" in node.unused
    np.testing.assert_allclose(img, lambert([0, 0, 1]), atol=1e-6)
    np.testing.assert_allclose(ref, lambert([0, 0, 1]), atol=1e-7)


@pytest.mark.parametrize(("precision", "drawn"), [("fragment", True), ("vertex", False)])
def test_explain_says_whether_the_map_is_drawn(tmp_path, precision, drawn):
    from lighthouse.frame.explain import explain

    write(tmp_path)
    text = SCENE.format(
        lights="[]", model="lambert", space="world", precision=precision, size=4, place="", eye=2
    )
    lines = "\n".join(explain(resolve(scene_from_text(text, str(tmp_path / "s.yaml")))))
    assert ("; maps: normal" in lines) == drawn
    assert ("normal map (drawn per fragment only" in lines) != drawn
    assert ("USE_NORMAL_MAP" in lines) == drawn  # compiled only where drawn
