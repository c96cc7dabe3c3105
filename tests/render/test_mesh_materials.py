"""Mesh files render in their own materials: each part of a glTF in its colour and place (against
the exact reference, which ray-casts the parts' triangles), vertex colours, a texture's colour,
the sampler's wrap, and the scene's keys over the file's."""

from __future__ import annotations

import numpy as np
import pytest

from lighthouse.exact.scene import reference_image
from lighthouse.frame.explain import explain
from lighthouse.scene import load_scene, resolve
from tests.handderived.hand import srgb_decode
from tests.helpers import STEP, assert_close, covered
from tests.mesh_builders import box_mesh, png_bytes, quad, write_gltf

MATERIALS = [
    {"name": "red", "pbrMetallicRoughness": {"baseColorFactor": [0.8, 0.1, 0.1, 1], "roughnessFactor": 0.5}},
    {"name": "blue", "pbrMetallicRoughness": {"baseColorFactor": [0.1, 0.2, 0.9, 1]}},
]
FACE_COLORS = [[1, 1, 0], [0, 1, 1], [1, 0, 1], [1, 1, 1], [0.5, 0.5, 0.5], [0, 1, 0]]
NODES = [
    {
        "name": "body",
        "mesh": 0,
        "translation": [-1.2, 0, 0],
        "rotation": [0.2, 0.3, 0, 0.932],
        "children": [1],
    },
    {"name": "wheel", "mesh": 1, "translation": [0, -1.2, 0], "scale": [0.5, 0.5, 0.5]},
    {"name": "paint", "mesh": 2, "translation": [1.2, 0, 0], "rotation": [0, 0.38, 0.2, 0.9]},
]
SCENE = """
camera: {position: [0.5, 1, 6], target: [0, -0.3, 0]}
lights: [{type: point, position: [2, 3, 4]}, {type: directional, direction: [1, -0.3, -1], intensity: 0.3}]
objects: [{name: car, mesh: car.glb, rotate: [0, 20, 0]}]
shading: {model: MODEL, precision: PRECISION}
render: {size: [200, 160], background: [0, 0, 0, 0]}
"""


def car(tmp_path, model="blinn-phong", precision="fragment", overrides=()):
    vc = box_mesh(colors=np.repeat(FACE_COLORS, 6, axis=0))
    write_gltf(tmp_path / "car.glb", [box_mesh(material=0), box_mesh(material=1), vc], NODES, MATERIALS)
    (tmp_path / "s.yaml").write_text(SCENE.replace("MODEL", model).replace("PRECISION", precision))
    return resolve(load_scene(tmp_path / "s.yaml", overrides))


@pytest.mark.parametrize("model", ["lambert", "blinn-phong", "gooch"])
def test_every_part_matches_the_reference_in_its_place_and_colour(session, tmp_path, model):
    scene = car(tmp_path, model)
    gl, ref = session.render(scene), reference_image(scene)
    mask = covered(gl, ref.mask)
    assert mask.sum() > 2500
    # Flat faces, so per fragment nothing is approximated: the renders agree to rounding.
    # measured 0.00001 steps; the 0.01 floor
    assert_close(f"mesh-parts-{model}", gl, ref.rgba, mask, rmse=0.01 * STEP, frac=0.001)
    for k in range(3):  # each part covers its own pixels (its matrix, its node's place)
        assert (mask & (ref.object_index == k)).sum() > 250


def test_each_part_shows_its_own_colour(session, tmp_path):
    """Lambert under a light from the eye: a face's colour is its albedo times N.L, so a part's
    mean colour divided by its mean luminance factor gives back its material's colour."""
    scene = car(tmp_path, "lambert")
    gl, ref = session.render(scene), reference_image(scene)
    mask = covered(gl, ref.mask)
    body = gl[..., :3][mask & (ref.object_index == 0)]
    wheel = gl[..., :3][mask & (ref.object_index == 1)]
    # Both lit by the same lights: the channel ratios are the material's (0.8, 0.1, 0.1), (0.1, 0.2, 0.9).
    np.testing.assert_allclose(body.mean(0) / body.mean(0)[0], [1, 0.125, 0.125], atol=0.01)
    np.testing.assert_allclose(wheel.mean(0) / wheel.mean(0)[2], [0.1 / 0.9, 0.2 / 0.9, 1], atol=0.01)
    # The vertex-coloured part: its faces are pure yellow, cyan, magenta, white, grey, green.
    paint = gl[..., :3][mask & (ref.object_index == 2)]
    hue = np.round(paint / paint.max(axis=1, keepdims=True), 2)
    assert {tuple(h) for h in hue} <= {
        tuple(map(float, c)) for c in ([1, 1, 0], [0, 1, 1], [1, 0, 1], [1, 1, 1], [0, 1, 0])
    }


@pytest.mark.parametrize("precision", ["vertex", "face"])
def test_vertex_colours_at_every_precision(session, tmp_path, precision):
    scene = car(tmp_path, "lambert", precision)
    gl, ref = session.render(scene), reference_image(scene)
    # Flat faces: per face the per-fragment result; Gouraud interpolates the point light's N.L
    # across a face (measured: at most 1.5 steps off), the vertex colours as they are.
    tol = 2 * STEP if precision == "vertex" else STEP
    # measured 0.37 steps per vertex (3x would be 1.1: kept at 0.5), 0.00001 per face (the 0.01 floor)
    rmse = (0.5 if precision == "vertex" else 0.01) * STEP
    mask = covered(gl, ref.mask)
    assert_close(f"mesh-parts-{precision}", gl, ref.rgba, mask, rmse=rmse, frac=0.001, pixel_tol=tol)


def test_the_scene_colour_wins_over_the_file_and_a_part_over_the_object(session, tmp_path):
    scene = car(
        tmp_path,
        "lambert",
        overrides=[
            "objects[0].material.color=[0, 0.5, 0]",
            "objects[0].parts.wheel.material.color=[0.5, 0, 0]",
        ],
    )
    gl, ref = session.render(scene), reference_image(scene)
    mask = covered(gl, ref.mask)
    body = gl[..., :3][mask & (ref.object_index == 0)]
    wheel = gl[..., :3][mask & (ref.object_index == 1)]
    assert body[:, 1].min() > 0.05 and body[:, [0, 2]].max() == 0  # green only
    assert wheel[:, 0].min() > 0.05 and wheel[:, 1:].max() == 0  # red only
    # measured 0.00001 steps; the 0.01 floor
    assert_close("mesh-parts-precedence", gl, ref.rgba, mask, rmse=0.01 * STEP, frac=0.001)


TEXTURED = """
camera: {position: [0, 0, 5], target: [0, 0, 0], projection: orthographic, height: 2}
lights: [{type: directional, direction: [0, 0, -1]}]
objects: [{mesh: sticker.glb}]
shading: {model: lambert}
render: {size: [64, 64], background: [0, 0, 0, 0]}
"""


def sticker(tmp_path, image: bytes, wrap: int, uv_scale: float = 1.0):
    mesh = {**quad(2.0), "material": 0}
    mesh["uvs"] = (np.asarray(mesh["uvs"]) * uv_scale).tolist()
    write_gltf(
        tmp_path / "sticker.glb",
        [mesh],
        [{"name": "s", "mesh": 0}],
        [{"name": "m", "pbrMetallicRoughness": {"baseColorTexture": {"index": 0}}}],
        images=[image],
        samplers=[{"wrapS": wrap, "wrapT": wrap}],
        textures=[{"source": 0, "sampler": 0}],
    )
    (tmp_path / "s.yaml").write_text(TEXTURED)
    return resolve(load_scene(tmp_path / "s.yaml"))


def test_an_embedded_textures_colour_appears(session, tmp_path):
    scene = sticker(tmp_path, png_bytes([200, 40, 30]), 10497)
    img = session.render(scene)
    inside = img[..., 3] > 0
    assert inside.sum() == 64 * 64  # the quad fills the frame
    # N.L = 1 and a white factor: the texel decoded from sRGB, within 2 steps (8-bit texture).
    expected = srgb_decode(np.array([200, 40, 30]))
    np.testing.assert_allclose(
        img[..., :3][inside], np.broadcast_to(expected, (inside.sum(), 3)), atol=2 * STEP
    )
    assert not (tmp_path / "textures").exists() and sorted(p.name for p in tmp_path.iterdir()) == [
        "s.yaml",
        "sticker.glb",
    ]  # nothing written to disk to load it


def test_the_samplers_wrap_repeats_or_clamps(session, tmp_path):
    a, b = [200, 40, 30], [20, 60, 220]
    cells = np.repeat(np.repeat(np.array([[a, b]], dtype=np.uint8), 32, 0), 32, 1)  # left red, right blue
    flips = {}
    for name, wrap in (("repeat", 10497), ("clamp", 33071)):
        img = session.render(sticker(tmp_path, png_bytes(cells), wrap, uv_scale=2.0))
        row = img[32, :, 2] > img[32, :, 0]
        flips[name] = int(np.count_nonzero(row[1:] != row[:-1]))
    assert flips == {"repeat": 3, "clamp": 1}


def test_explain_names_each_parts_material_source_and_what_is_not_drawn(tmp_path):
    scene = car(tmp_path, overrides=["objects[0].parts.wheel.material.color=[1, 0, 0]"])
    text = "\n".join(explain(scene))
    assert "car/body: car.glb" in text and "material from file" in text.split("car/body")[1].split("\n")[0]
    assert "material from scene" in text.split("car/wheel")[1].split("\n")[0]
    assert text.count("metallic-roughness") == 1
    assert (
        "not drawn from mesh files (their parts' lighting models do not use them): metallic-roughness (car/body)"
        in text
    )
