"""Transparent objects (material.alpha_mode: blend; glTF's alphaMode BLEND): the forward pass draws
them after the opaque ones, farthest first by object, composited by "over"; the reference
composites every surface along each ray in its own order (exact/see_through.py).

Worked by hand: planes facing the orthographic eye, lit head-on under Lambert (n . L = 1), so each
surface's colour is its albedo and each pixel the "over" composite of the albedos in order:
c = a c_s + (1 - a) c, farthest first. Before, BLEND was drawn opaque and listed as unused."""

from __future__ import annotations

import numpy as np
import pytest

from lighthouse.exact.scene import reference_image
from lighthouse.scene import resolve, scene_from_text
from tests.mesh_builders import box_mesh, write_gltf

GREEN, RED, BLUE = np.array([0.2, 0.8, 0.2]), np.array([1.0, 0.0, 0.0]), np.array([0.0, 0.0, 1.0])
OPAQUE = "{mesh: plane, rotate: [90, 0, 0], material: {color: [0.2, 0.8, 0.2]}}"


def see_through(color, alpha, z, extra=""):
    c = ", ".join(str(float(x)) for x in color)
    return (
        f"{{mesh: plane, rotate: [90, 0, 0], translate: [0, 0, {z}]{extra}, "
        f"material: {{color: [{c}], alpha: {alpha}, alpha_mode: blend}}}}"
    )


def render(session, tmp_path, objects, extra="", size=8, shading="", render_keys=""):
    text = (
        "camera: {position: [0, 0, 4], target: [0, 0, 0], projection: orthographic, height: 2}\n"
        "lights: [{type: directional, direction: [0, 0, -1]}]\n"
        f"objects: [{', '.join(objects)}]\n"
        f"shading: {{model: lambert{shading}}}\nrender: {{size: [{size}, {size}]{render_keys}}}\n{extra}"
    )
    scene = resolve(scene_from_text(text, str(tmp_path / "s.yaml")))
    return scene, session.render(scene), reference_image(scene).rgba.reshape(size, size, 4)


def over(*layers):
    """The composite of (colour, alpha) layers listed farthest first, over an opaque start."""
    c = np.asarray(layers[0][0], dtype=np.float64)
    for colour, alpha in layers[1:]:
        c = alpha * np.asarray(colour) + (1 - alpha) * c
    return c


@pytest.mark.parametrize("order", ["near first", "far first"])
@pytest.mark.parametrize("precision", ["fragment", "vertex"])
def test_transparent_objects_composite_farthest_first_whatever_their_order(
    session, tmp_path, order, precision
):
    near, far = see_through(RED, 0.5, 0.5), see_through(BLUE, 0.25, 0.25)
    listed = [near, far] if order == "near first" else [far, near]
    _, img, ref = render(session, tmp_path, [OPAQUE, *listed], shading=f", precision: {precision}")
    want = over((GREEN, 1), (BLUE, 0.25), (RED, 0.5))  # (0.575, 0.3, 0.2)
    # measured: the renderer and the reference within 1.2e-8 of the composite (float32 rounding)
    np.testing.assert_allclose(img[..., :3], np.broadcast_to(want, (8, 8, 3)), atol=3e-7)
    np.testing.assert_allclose(ref[..., :3], np.broadcast_to(want, (8, 8, 3)), atol=1e-7)
    np.testing.assert_allclose(img[..., 3], 1.0)
    # Drawn in the listed order, the near one first, the far one would cover it: (0.4375, 0.3, 0.35).
    assert np.abs(over((GREEN, 1), (RED, 0.5), (BLUE, 0.25)) - want).max() > 0.1


def test_over_the_background_the_alpha_composites_too(session, tmp_path):
    """Over a transparent background, alpha = a + (1 - a) alpha: 0.5 + 0.5 0.25 = 0.625 here."""
    _, img, ref = render(
        session, tmp_path, [see_through(RED, 0.5, 0.0)], render_keys=", background: [0, 0, 0, 0.25]"
    )
    np.testing.assert_allclose(img[..., 3], 0.625, atol=1e-7)
    np.testing.assert_allclose(ref[..., 3], 0.625, atol=1e-7)
    np.testing.assert_allclose(img[..., :3], np.broadcast_to(0.5 * RED, (8, 8, 3)), atol=1e-7)


def test_the_albedo_maps_alpha_multiplies_the_materials(session, tmp_path):
    """An 8 x 8 map, one texel a pixel: its alpha rises by column, 0 to 255, times alpha 0.5."""
    from PIL import Image

    alpha = np.round(np.linspace(0, 255, 8)).astype(np.uint8)
    rgba = np.zeros((8, 8, 4), dtype=np.uint8)
    rgba[..., 0], rgba[..., 3] = 255, alpha[None, :]
    Image.fromarray(rgba, "RGBA").save(tmp_path / "a.png")
    obj = "{mesh: plane, rotate: [90, 0, 0], translate: [0, 0, 0.5], "
    obj += "material: {color: [1, 1, 1], albedo_map: a.png, alpha: 0.5, alpha_mode: blend}}"
    _, img, ref = render(session, tmp_path, [OPAQUE, obj])
    a = 0.5 * alpha / 255.0
    want = a[None, :, None] * RED + (1 - a[None, :, None]) * GREEN
    np.testing.assert_allclose(img[..., :3], np.broadcast_to(want, (8, 8, 3)), atol=2e-7)
    np.testing.assert_allclose(ref[..., :3], np.broadcast_to(want, (8, 8, 3)), atol=1e-7)


def crossing_quads(tmp_path, lean=30.0, lift=0.01):
    """Two transparent quads through the view's centre, each leaning ``lean`` degrees about y the
    other way (red z = x tan, blue z = -x tan), red raised ``lift`` toward the eye: a glTF."""
    t = np.tan(np.radians(lean))
    mesh = []
    for k, sign in enumerate((1.0, -1.0)):
        z = lambda x: sign * x * t + (lift if k == 0 else 0.0)  # noqa: B023, E731
        n = np.array([-sign * np.sin(np.radians(lean)), 0.0, np.cos(np.radians(lean))])
        mesh.append({
            "positions": [[-1, -1, z(-1)], [1, -1, z(1)], [1, 1, z(1)], [-1, 1, z(-1)]],
            "normals": [n.tolist()] * 4,
            "indices": [0, 1, 2, 0, 2, 3],
            "material": k,
            "name": ("red", "blue")[k],
        })  # fmt: skip
    materials = [
        {"pbrMetallicRoughness": {"baseColorFactor": [*c, 0.5]}, "alphaMode": "BLEND", "doubleSided": True}
        for c in ([1, 0, 0], [0, 0, 1])
    ]
    write_gltf(tmp_path / "x.gltf", mesh, [{"mesh": 0}, {"mesh": 1}], materials)


def test_interpenetrating_objects_are_wrong_where_their_order_flips(session, tmp_path):
    """The classic failure, measured and guarded: two quads crossing at the view's centre, red's
    centre a hair nearer. The renderer draws blue, then red over it, everywhere; the per-pixel
    truth (the reference) has blue in front left of the crossing, where blue is nearer. Each side is
    what its order gives by hand (colours times cos 30 under the head-on light); they differ by
    0.217 on the left. bench/blend_order.py charts the error against the lean."""
    crossing_quads(tmp_path)
    _, img, ref = render(session, tmp_path, [OPAQUE.replace("rotate", "translate: [0, 0, -1], rotate"),
                                             "{mesh: x.gltf}"])  # fmt: skip
    cos = np.cos(np.radians(30))
    red_over = over((GREEN, 1), (BLUE * cos, 0.5), (RED * cos, 0.5))
    blue_over = over((GREEN, 1), (RED * cos, 0.5), (BLUE * cos, 0.5))
    left, right = (slice(None), slice(0, 4)), (slice(None), slice(4, 8))
    # measured: the renderer within 6.9e-9 of red over blue on both sides; the reference on each
    # side within 6.9e-9 of its own order
    np.testing.assert_allclose(img[..., :3], np.broadcast_to(red_over, (8, 8, 3)), atol=5e-7)
    np.testing.assert_allclose(ref[right][..., :3], np.broadcast_to(red_over, (8, 4, 3)), atol=2e-7)
    np.testing.assert_allclose(ref[left][..., :3], np.broadcast_to(blue_over, (8, 4, 3)), atol=2e-7)
    assert np.abs(red_over - blue_over).max() > 0.2


def test_a_closed_transparent_mesh_shows_its_front_faces_alone(session, tmp_path):
    """A glTF box (closed) at alpha 0.5 before the green plane: one layer, its front face, as the
    GPU culls a closed mesh's back faces; the reference's rays cull them too."""
    material = {"pbrMetallicRoughness": {"baseColorFactor": [1, 0, 0, 0.5]}, "alphaMode": "BLEND"}
    write_gltf(tmp_path / "box.gltf", [{**box_mesh(1.0), "material": 0}], [{"mesh": 0}], [material])
    box = "{mesh: box.gltf, translate: [0, 0, 1]}"
    scene, img, ref = render(session, tmp_path, [OPAQUE, box])
    [_, node] = scene.nodes
    assert node.material.alpha_mode == "blend" and node.material.alpha == 0.5
    assert not any("BLEND" in u for u in node.unused)
    want = over((GREEN, 1), (RED, 0.5))
    centre = (slice(3, 5), slice(3, 5))
    np.testing.assert_allclose(img[centre][..., :3], np.broadcast_to(want, (2, 2, 3)), atol=3e-7)
    np.testing.assert_allclose(ref[centre][..., :3], np.broadcast_to(want, (2, 2, 3)), atol=1e-7)
    assert np.abs(over((GREEN, 1), (RED, 0.5), (RED, 0.5)) - want).max() > 0.1  # two layers


def test_a_transparent_sphere_shows_its_front_alone(session, tmp_path):
    """A sphere of radius 0.5 at alpha 0.5 before the green plane: its front, lit n . L = n_z, over
    the plane; its back (closed, so culled, and facing away from the light) adds no second layer,
    in the renderer (detail 64) and in the reference's exact sphere (its own roots and culling)."""
    sphere = "{mesh: sphere, detail: 64, scale: 0.5, translate: [0, 0, 1], material: {color: [1, 0, 0], alpha: 0.5, alpha_mode: blend}}"
    _, img, ref = render(session, tmp_path, [OPAQUE, sphere])
    # The four centre pixels' centres, (+-0.125, +-0.125) from the axis: n_z = sqrt(r^2 - x^2 - y^2) / r.
    nz = np.sqrt(0.25 - 2 * 0.125**2) / 0.5
    want = over((GREEN, 1), (RED * nz, 0.5))
    centre = (slice(3, 5), slice(3, 5))
    # measured: the reference within 7.6e-9, the tessellated sphere within 2.7e-5 (its normals)
    np.testing.assert_allclose(ref[centre][..., :3], np.broadcast_to(want, (2, 2, 3)), atol=1e-6)
    np.testing.assert_allclose(img[centre][..., :3], np.broadcast_to(want, (2, 2, 3)), atol=1e-4)
    # its back composited too, a black layer (lit from behind) between: the plane's green halved
    assert np.abs(over((GREEN, 1), ((0, 0, 0), 0.5), (RED * nz, 0.5)) - want).max() > 0.1


def test_screen_space_draws_a_transparent_object_in_eye_space(session, tmp_path):
    """The geometry buffer holds one surface a pixel: a transparent object is lit in eye space by
    the forward pass, after the screen-space passes have drawn the opaque ones (the same image)."""
    objects = [OPAQUE, see_through(RED, 0.5, 0.5)]
    scene, img, _ = render(session, tmp_path, objects, shading=", space: screen")
    assert [n.shading.space for n in scene.nodes] == ["screen", "eye"]
    _, eye, _ = render(session, tmp_path, objects, shading=", space: eye")
    # A screen-space frame's colour buffer is half float (its geometry-buffer layout's): 0.6 is
    # stored as 0.59998, and so on, within 9.8e-5 (measured) of the eye-space frame's float32.
    np.testing.assert_allclose(img, eye, atol=2e-4)
    np.testing.assert_allclose(
        img[..., :3], np.broadcast_to(over((GREEN, 1), (RED, 0.5)), (8, 8, 3)), atol=2e-4
    )


def test_a_post_outline_traces_the_opaque_surfaces_alone(session, tmp_path):
    """A transparent plane half the view's size before an opaque one filling it, under a Sobel
    outline: the transparent plane's border is no edge in the geometry buffer (it is not written
    there), so no line is drawn and every pixel is its composite."""
    small = see_through(RED, 0.5, 0.5, extra=", scale: 0.5")
    _, img, _ = render(session, tmp_path, [OPAQUE, small], extra="outline: {method: sobel}\n", size=16)
    inside = np.zeros((16, 16), dtype=bool)
    inside[4:12, 4:12] = True
    np.testing.assert_allclose(
        img[inside][:, :3], np.broadcast_to(over((GREEN, 1), (RED, 0.5)), (64, 3)), atol=3e-7
    )
    np.testing.assert_allclose(img[~inside][:, :3], np.broadcast_to(GREEN, (192, 3)), atol=3e-7)


def test_a_transparent_object_casts_its_whole_shadow(session, tmp_path):
    """Drawn whole into the shadow map (and whole in the reference's shadow rays): under a
    transparent plane half the view's size, the opaque plane gets none of the shadowed light."""
    small = see_through(RED, 0.5, 0.5, extra=", scale: 0.5")
    light = "lights: [{type: directional, direction: [0, 0, -1], shadow: true}]\n"
    text_objects = [OPAQUE, small]
    text = (
        "camera: {position: [0, 0, 4], target: [0, 0, 0], projection: orthographic, height: 2}\n"
        f"{light}objects: [{', '.join(text_objects)}]\nshading: {{model: lambert}}\nrender: {{size: [16, 16]}}\n"
    )
    scene = resolve(scene_from_text(text, str(tmp_path / "shadow.yaml")))
    img, ref = session.render(scene), reference_image(scene).rgba.reshape(16, 16, 4)
    shadowed = over((np.zeros(3), 1), (RED, 0.5))  # the floor unlit under it
    for image in (img, ref):
        np.testing.assert_allclose(image[6:10, 6:10, :3], np.broadcast_to(shadowed, (4, 4, 3)), atol=1e-6)
        np.testing.assert_allclose(image[:2, :2, :3], np.broadcast_to(GREEN, (2, 2, 3)), atol=1e-6)


def test_explain_says_it_is_transparent(tmp_path):
    from lighthouse.frame.explain import explain

    text = f"objects: [{OPAQUE}, {see_through(RED, 0.5, 0.5)}]\n"
    lines = explain(resolve(scene_from_text(text, str(tmp_path / "s.yaml"))))
    said = [line for line in lines if "transparent (alpha 0.5)" in line]
    assert len(said) == 1 and "objects[1]" in said[0]
    assert any("USE_ALPHA_BLEND" in line for line in lines)


def test_a_hull_outline_is_not_drawn_on_a_transparent_object_and_says_so(session, tmp_path):
    """The hull is a dark shell behind the object, which an opaque one hides: through a transparent
    one it showed whole (the object drawn black, before). It is left out, with one warning."""
    hulled = see_through(RED, 0.5, 0.5, extra=", scale: 0.5, outline: {method: hull, width: 3}")
    scene, img, _ = render(session, tmp_path, [OPAQUE, hulled], size=16)
    assert scene.nodes[1].outline is None
    [said] = [w for w in scene.warnings if "hull outline is not drawn" in w]
    assert said.startswith(str(tmp_path / "s.yaml")) and "objects[1]" in said and "\n" not in said
    inside = np.zeros((16, 16), dtype=bool)
    inside[4:12, 4:12] = True
    want = over((GREEN, 1), (RED, 0.5))
    np.testing.assert_allclose(img[inside][:, :3], np.broadcast_to(want, (64, 3)), atol=3e-7)
