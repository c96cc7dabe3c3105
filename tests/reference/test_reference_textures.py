"""Albedo maps in the exact reference (lighthouse/exact/textures.py): its texture coordinates on
the primitives agree with the ones the renderer's meshes carry at their vertices, bilinear
sampling gives back the texels at their centres and their average between, repeat and clamp
differ only across an edge, and a smooth map renders as the reference says. Before, the reference
drew no map at all, and a textured cell's error figures (100 steps and more) measured that."""

from __future__ import annotations

import numpy as np
import pytest
from PIL import Image

from lighthouse.exact.scene import reference_image
from lighthouse.exact.textures import primitive_uv, sample
from lighthouse.scene import primitives, resolve, scene_from_text
from tests.helpers import STEP, assert_close, covered


@pytest.mark.parametrize(
    ("shape", "mesh"),
    [
        ("sphere", primitives.sphere(12)),
        ("icosphere", primitives.icosphere(2)),
        ("plane", primitives.plane(4)),
    ],
)
def test_the_primitives_texture_coordinates_are_the_meshes(shape, mesh):
    p, uv = np.asarray(mesh.positions, np.float64), np.asarray(mesh.uvs, np.float64)
    mine = primitive_uv(shape, p)
    # Where u is undefined (the poles) or two vertices share a point (the seam at u = 0 and 1), the
    # mesh chooses; everywhere else the two must be the same point of the texture.
    away = (np.abs(p[:, 1]) < 0.999) & (np.abs(uv[:, 0] - 1) > 1e-6) & (np.abs(uv[:, 0]) > 1e-6)
    assert away.sum() > 0.5 * len(p)
    np.testing.assert_allclose(mine[away], uv[away], atol=2e-6)  # float32 vertices


def test_bilinear_sampling_by_hand():
    texels = np.array([[[0.0, 0, 0], [1, 0, 0]], [[0, 1, 0], [0, 0, 1]]])  # row 0 at the top
    centres = np.array([[0.25, 0.75], [0.75, 0.75], [0.25, 0.25], [0.75, 0.25]])  # v up
    np.testing.assert_array_equal(sample(texels, centres, "clamp"), texels.reshape(-1, 3))
    np.testing.assert_allclose(sample(texels, np.array([[0.5, 0.5]]), "clamp"), [[0.25, 0.25, 0.25]])
    # At u = 0 (the left edge, half a texel out of the centres): clamp holds the left column,
    # repeat averages it with the right one across the edge.
    edge = np.array([[0.0, 0.75]])
    np.testing.assert_allclose(sample(texels, edge, "clamp"), [[0, 0, 0]])
    np.testing.assert_allclose(sample(texels, edge, "repeat"), [[0.5, 0, 0]])


def test_a_smooth_map_renders_as_the_reference_says(session, tmp_path, monkeypatch):
    """A 64-texel gradient (magnified, so no mip level averages it away) on a plane seen from above
    under a light from the eye: colour x texel x N.L per fragment."""
    ramp = np.linspace(0, 255, 64).astype(np.uint8)
    rgb = np.stack(
        [np.tile(ramp, (64, 1)), np.tile(ramp[:, None], (1, 64)), np.full((64, 64), 128, np.uint8)], -1
    )
    Image.fromarray(rgb).save(tmp_path / "ramp.png")
    monkeypatch.chdir(tmp_path)
    scene = resolve(scene_from_text(
        "camera: {position: [0, 4, 0], target: [0, 0, 0], up: [0, 0, -1], projection: orthographic, height: 2.2}\n"
        "lights: [{type: directional, direction: [0, -1, 0]}]\n"
        "objects: [{mesh: plane, detail: 8, material: {color: [1, 1, 1], albedo_map: ramp.png, albedo_wrap: clamp}}]\n"
        "shading: {model: lambert}\nrender: {size: [160, 160], background: [0, 0, 0, 0]}\n"
    ))  # fmt: skip
    gl, ref = session.render(scene), reference_image(scene)
    mask = covered(gl, ref.mask)
    assert mask.sum() > 0.6 * mask.size
    assert ref.rgba[..., :2][mask].std(axis=0).min() > 0.1  # the map shows: two ramps, not one colour
    # measured 0.18 steps (the texture unit's filtering); under 3x
    assert_close("reference-albedo-ramp", gl, ref.rgba, mask, rmse=0.3 * STEP, frac=0.001)
