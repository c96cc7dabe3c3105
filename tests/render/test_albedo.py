"""Albedo maps: a checker lands where the UVs say, decoded from sRGB, repeating or clamped."""

from __future__ import annotations

import numpy as np
from PIL import Image

from lighthouse.output.encode import srgb_to_linear
from lighthouse.scene import load_scene, resolve

RED, BLUE = (200, 40, 30), (20, 60, 220)


def checker(path, cells=8, size=64):
    i, j = np.meshgrid(np.arange(size), np.arange(size), indexing="ij")
    odd = ((i // (size // cells)) + (j // (size // cells))) % 2 == 1
    img = np.where(odd[..., None], np.array(BLUE, np.uint8), np.array(RED, np.uint8)).astype(np.uint8)
    Image.fromarray(img).save(path)


def test_a_checker_on_a_plane_lands_where_its_uvs_say(session, tmp_path):
    checker(tmp_path / "checker.png")
    (tmp_path / "s.yaml").write_text("""
camera: {position: [0, 5, 0.0001], target: [0, 0, 0], up: [0, 0, -1], projection: orthographic, height: 2}
lights: [{type: directional, direction: [0, -1, 0]}]
objects: [{mesh: plane, material: {color: [1, 1, 1], albedo_map: checker.png}}]
shading: {model: lambert}
render: {size: [128, 128], background: [0, 0, 0, 0]}
""")
    img = session.render(resolve(load_scene(tmp_path / "s.yaml")))
    # Pixel centre -> plane point (x right, z down the image) -> uv -> image cell (row 0 = top = v 1).
    c = (np.arange(128) + 0.5) / 128 * 2 - 1
    x, z = np.meshgrid(c, c)  # rows run along +z (the camera's up is -z)
    u, v = (x + 1) / 2, 1 - (z + 1) / 2
    col, row = np.floor(u * 8).astype(int), np.floor((1 - v) * 8).astype(int)
    expected = np.where(
        ((row + col) % 2 == 1)[..., None],
        srgb_to_linear(np.array(BLUE) / 255),
        srgb_to_linear(np.array(RED) / 255),
    )
    # Away from the cells' borders (trilinear filtering blends across them).
    fu, fv = (u * 8) % 1, ((1 - v) * 8) % 1
    inner = (np.abs(fu - 0.5) < 0.3) & (np.abs(fv - 0.5) < 0.3)
    assert inner.sum() > 5000
    np.testing.assert_allclose(img[..., :3][inner], expected[inner], atol=2 / 255)


def test_repeat_and_clamp_outside_the_unit_square(session, tmp_path):
    checker(tmp_path / "checker.png", cells=2)
    # A quad whose UVs run to 2: repeat shows the checker twice across, clamp smears the last texels.
    (tmp_path / "quad.obj").write_text(
        "v -1 0 1\nv 1 0 1\nv 1 0 -1\nv -1 0 -1\nvt 0 0\nvt 2 0\nvt 2 2\nvt 0 2\n"
        "vn 0 1 0\nf 1/1/1 2/2/1 3/3/1\nf 1/1/1 3/3/1 4/4/1\n"
    )
    scene = """
camera: {position: [0, 5, 0.0001], target: [0, 0, 0], up: [0, 0, -1], projection: orthographic, height: 2}
lights: [{type: directional, direction: [0, -1, 0]}]
objects: [{mesh: quad.obj, material: {color: [1, 1, 1], albedo_map: checker.png, albedo_wrap: WRAP}}]
shading: {model: lambert}
render: {size: [64, 64], background: [0, 0, 0, 0]}
"""
    rows = {}
    for wrap in ("repeat", "clamp"):
        (tmp_path / f"{wrap}.yaml").write_text(scene.replace("WRAP", wrap))
        img = session.render(resolve(load_scene(tmp_path / f"{wrap}.yaml")))
        rows[wrap] = img[8, :, 2] > img[8, :, 0]  # blue or red, along the top row
    flips = lambda a: int(np.count_nonzero(a[1:] != a[:-1]))  # noqa: E731
    assert flips(rows["repeat"]) == 3  # two periods of a 2-cell checker
    assert flips(rows["clamp"]) == 1  # one period, then the edge texel held
