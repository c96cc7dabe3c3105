"""A glTF sampler's filters (scene/samplers.py: magFilter and minFilter), drawn as the file says:
before, every map was read trilinear and a nearest filter listed as not drawn (pixel art came out
blurred). Pixels worked out by hand on a quad filling an orthographic view, lit head-on under
Lambert with no ambient term, so each pixel is the texture's linear value there."""

from __future__ import annotations

import numpy as np
import pytest

from lighthouse.exact.scene import reference_image
from lighthouse.scene import resolve, scene_from_text
from tests.handderived.hand import srgb_decode
from tests.mesh_builders import png_bytes, quad, write_gltf

SCENE = """
camera: {{position: [0, 0, 2], target: [0, 0, 0], projection: orthographic, height: 1}}
lights: [{{type: directional, direction: [0, 0, -1]}}]
objects: [{{mesh: m.gltf, material: {{ka: 0{albedo}}}}}]
shading: {{model: lambert}}
render: {{size: [{size}, {size}]}}
"""


def render(session, tmp_path, texels: np.ndarray, sampler: dict, size: int, albedo: str = ""):
    material = {"pbrMetallicRoughness": {"baseColorTexture": {"index": 0}}, "doubleSided": True}
    write_gltf(tmp_path / "m.gltf", [{**quad(), "material": 0}], [{"mesh": 0}], [material],
               images=[png_bytes(texels)], textures=[{"source": 0, "sampler": 0}], samplers=[sampler])  # fmt: skip
    scene = resolve(scene_from_text(SCENE.format(size=size, albedo=albedo), str(tmp_path / "s.yaml")))
    return scene, session.render(scene)[..., :3]


TEXELS = np.random.default_rng(3).integers(0, 256, (16, 16, 3)).astype(np.uint8)
LINEAR = srgb_decode(TEXELS.astype(np.float64))  # what the GPU's sRGB texture holds


def test_nearest_magnification_shows_each_texel_whole(session, tmp_path):
    """4 x 4 texels over 64 x 64 pixels: each texel a 16 x 16 block of its own colour, to the
    edges (linear filtering blends the blocks' outer rows into their neighbours)."""
    texels = TEXELS[:4, :4]
    scene, img = render(session, tmp_path, texels, {"magFilter": 9728}, 64)
    assert scene.nodes[0].albedo_sampler.mag == "nearest" and scene.nodes[0].unused == ()
    want = np.repeat(np.repeat(srgb_decode(texels.astype(np.float64)), 16, axis=0), 16, axis=1)
    # measured: within 1.2e-3 (the GPU's 8-bit sRGB decode) of the texels, the reference 2.8e-8
    np.testing.assert_allclose(img, want, atol=2e-3)
    np.testing.assert_allclose(reference_image(scene).rgba.reshape(64, 64, 4)[..., :3], want, atol=1e-7)
    _, blended = render(session, tmp_path, texels, {"magFilter": 9729}, 64)
    assert np.abs(blended - want).max() > 0.1


def block_mean(rows: slice, cols: slice) -> np.ndarray:
    return LINEAR[rows, cols].reshape(-1, 3).mean(axis=0)


# Without levels: 10 x 10 texels over 4 x 4 pixels, so no pixel's centre falls on a texel's edge
# (nearest) or centre (linear). Pixel j's centre, u = (j + 1/2) / 4, is 2.5 j + 1.25 texels in.
TEN = LINEAR[:10, :10]


def nearest_texel(i, j):
    return TEN[int(np.floor(2.5 * i + 1.25)), int(np.floor(2.5 * j + 1.25))]


def bilinear(i, j):
    def weights(k):  # the texel to the left of the point (a texel's centre is 1/2 in) and its share
        p = 2.5 * k + 0.75
        return int(np.floor(p)), p - np.floor(p)

    (r, fr), (c, fc) = weights(i), weights(j)
    rows = (1 - fr) * TEN[r] + fr * TEN[r + 1]
    return (1 - fc) * rows[c] + fc * rows[c + 1]


# With levels: 16 x 16 texels over 4 x 4 pixels, the level of detail 2 exactly: level 2 (4 x 4)
# read at its texels' centres, the 4 x 4 blocks' means (as the GPU made the levels).
MINIFIED = {
    9728: (TEXELS[:10, :10], nearest_texel),
    9729: (TEXELS[:10, :10], bilinear),
    9984: (TEXELS, lambda i, j: block_mean(slice(4 * i, 4 * i + 4), slice(4 * j, 4 * j + 4))),
    9987: (TEXELS, lambda i, j: block_mean(slice(4 * i, 4 * i + 4), slice(4 * j, 4 * j + 4))),
}


def by_hand(code: int) -> np.ndarray:
    return np.array([[MINIFIED[code][1](i, j) for j in range(4)] for i in range(4)])


@pytest.mark.parametrize("code", list(MINIFIED))
def test_each_minification_filter_reads_its_texels(session, tmp_path, code):
    texels, _ = MINIFIED[code]
    _, img = render(session, tmp_path, texels, {"minFilter": code}, 4)
    want = by_hand(code)
    # measured: within 1.2e-3 of the texels (no levels: the GPU's 8-bit sRGB decode), 4.4e-3 of the
    # block means (the levels stored 8-bit sRGB, each rounded)
    np.testing.assert_allclose(img, want, atol=2e-3 if code in (9728, 9729) else 1e-2)
    # the other filter on the same texels: 0.05 and more away
    other = {9728: 9729, 9729: 9728, 9984: 9728, 9987: 9728}[code]
    if code in (9728, 9729):
        assert np.abs(by_hand(other) - img).max() > 0.05
    else:
        _, nearest = render(session, tmp_path, texels, {"minFilter": 9728}, 4)
        assert np.abs(nearest - img).max() > 0.05


def test_a_scenes_own_albedo_map_is_read_trilinear(session, tmp_path):
    """The scene's albedo_map replaces the file's texture, and the file's filters go with it."""
    (tmp_path / "own.png").write_bytes(png_bytes(TEXELS[:4, :4]))
    scene, _ = render(
        session, tmp_path, TEXELS[:4, :4], {"magFilter": 9728}, 4, albedo=", albedo_map: own.png"
    )
    assert scene.nodes[0].albedo_sampler.mag == "linear"
