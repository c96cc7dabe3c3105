"""Albedo maps at per-vertex precision: the vertex stage reads the map's full-resolution level
(it has no derivatives to pick a mip with), so a 2x2 checker clamped at the plane's corners gives
each corner its own texel, white or black; a coarser level would give every corner the same grey."""

from __future__ import annotations

import numpy as np
from PIL import Image

from lighthouse.scene import resolve, scene_from_text


def test_vertex_precision_reads_level_zero_of_the_map(session, tmp_path, monkeypatch):
    Image.fromarray(np.array([[[255] * 3, [0] * 3], [[0] * 3, [255] * 3]], np.uint8)).save(tmp_path / "c.png")
    monkeypatch.chdir(tmp_path)
    text = """
camera: {position: [0, 4, 0], target: [0, 0, 0], up: [0, 0, -1], projection: orthographic, height: 4}
lights: [{type: directional, direction: [0, -1, 0], intensity: 0.8}]
shading: {model: lambert, precision: vertex}
render: {size: [64, 64], background: [0, 0, 0, 0]}
objects: [{mesh: plane, detail: 1, scale: 1.8, material: {color: [1, 0.5, 0.25], albedo_map: c.png, albedo_wrap: clamp}}]
"""
    img = session.render(resolve(scene_from_text(text)))
    # The plane spans x, z in [-1.8, 1.8]: pixels 3.2 .. 60.8; sample 1.5 px inside each corner.
    corners = [img[r, c, :3] for r in (5, 58) for c in (5, 58)]
    bright = [c for c in corners if c[0] > 0.5]
    dark = [c for c in corners if c[0] < 0.3]
    assert len(bright) == 2 and len(dark) == 2, corners  # white diagonal, black diagonal: no grey level
    # Near a white vertex the colour is the material's times the white texel times N.L, less the
    # share Gouraud interpolation already takes from its black neighbours (1.5 px of 57).
    for c in bright:
        np.testing.assert_allclose(c / c[0], [1, 0.5, 0.25], rtol=1e-3)
        assert 0.8 * 0.85 < c[0] <= 0.8
