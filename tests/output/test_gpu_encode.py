"""8-bit output encoded on the GPU (lighthouse/frame/encode.py, issue #12): the bytes equal the CPU
encoding (lighthouse/output/encode.py) within one step, on both backends, for every kind of frame
(single-sample, multisampled, a post-process outline, screen space, transparent background, linear
encoding, values past 1 and in the darks); the same bytes on every render; a non-finite pixel
refuses the image; the bytes are what the PNG holds."""

from __future__ import annotations

import numpy as np
import pytest
from PIL import Image

from lighthouse.frame import Renderer
from lighthouse.output.encode import to_8bit
from lighthouse.scene import resolve, scene_from_text
from tests.helpers import run_cli

BASE = """
camera: {position: [0.3, 0.4, 3.5], target: [0, 0, 0], fov: 45}
lights: [{type: point, position: [2, 2, 3], intensity: 3}, {type: directional, direction: [-1, 0, -0.2], intensity: 0.02}]
objects:
  - {mesh: sphere, detail: 32, material: {color: [0.8, 0.3, 0.2], ks: 0.8, shininess: 32}}
  - {mesh: plane, scale: 3, translate: [0, -1, 0], material: {color: [0.02, 0.03, 0.05]}}
shading: {model: blinn-phong, precision: fragment}
"""
FRAMES = {
    "plain": "render: {size: [160, 120]}",
    "msaa": "render: {size: [160, 120], samples: 4}",
    "sobel": "render: {size: [160, 120]}\noutline: {method: sobel}",
    "screen space": "render: {size: [160, 120]}\nshading: {model: blinn-phong, space: screen}",
    "transparent": "render: {size: [160, 120], background: [0.2, 0.4, 0.6, 0.5]}",
    "linear": "render: {size: [160, 120], encoding: linear}",
}


def frame(name: str):
    text = BASE + FRAMES[name] + "\n"
    if name == "screen space":
        text = text.replace("shading: {model: blinn-phong, precision: fragment}\n", "")
    return resolve(scene_from_text(text))


def compare(session, name: str) -> None:
    scene = frame(name)
    r = scene.render
    alpha = len(r.background) == 4 and r.background[3] < 1
    image = session.render(scene)
    assert image[..., :3].max() > 1.0 and (image[..., :3] < 0.06).any()  # past 1 and in the darks
    cpu = to_8bit(image, r.encoding, alpha)
    drawn = session.draw(scene, encode=(r.encoding, alpha))
    assert drawn.image is None and drawn.finite and drawn.passes[-1] == "encode"
    assert drawn.pixels.shape == cpu.shape and drawn.pixels.dtype == np.uint8
    d = np.abs(drawn.pixels.astype(int) - cpu.astype(int))
    assert d.max() <= 1, f"{name}: {d.max()} steps"
    # float32 pow on either side: only pixels within rounding of a code boundary may differ
    assert (d > 0).mean() < 0.002, f"{name}: {(d > 0).mean():.3%} of bytes differ"
    again = session.draw(scene, encode=(r.encoding, alpha)).pixels
    assert np.array_equal(again, drawn.pixels)  # deterministic


@pytest.mark.parametrize("name", list(FRAMES))
def test_gpu_bytes_equal_the_cpu_encoding_within_a_step(session, name):
    compare(session, name)


def test_the_same_on_osmesa():
    with Renderer(backend="osmesa") as osmesa:
        for name in ("plain", "transparent", "linear"):
            compare(osmesa, name)


def test_a_non_finite_pixel_refuses_the_image(session):
    frame_ = session.frame
    frame_.gpu.use()
    w, h = 8, 4
    data = np.full((h, w, 4), 0.5, np.float32)
    data[2, 3, 1] = np.nan
    tex = frame_.ctx.texture((w, h), 4, data.tobytes(), dtype="f4")
    try:
        pixels, finite = frame_.encoder.run(tex, (w, h), "srgb", False)
        assert not finite
        data[2, 3, 1] = np.inf
        tex.write(data.tobytes())
        assert not frame_.encoder.run(tex, (w, h), "srgb", False)[1]
        data[2, 3, 1] = 0.5
        tex.write(data.tobytes())
        pixels, finite = frame_.encoder.run(tex, (w, h), "linear", True)
        assert finite and (pixels == 128).all()  # rint(0.5 * 255) = 128 on both paths
    finally:
        tex.release()


def test_the_png_holds_the_gpu_bytes(tmp_path, session):
    """render writes what the GPU encoded: decoding the PNG gives the encoding's bytes."""
    path = tmp_path / "s.yaml"
    path.write_text(BASE + FRAMES["transparent"] + "\n")
    out = tmp_path / "o.png"
    assert run_cli("render", str(path), "-o", str(out)) == 0
    scene = frame("transparent")
    expected = session.draw(scene, encode=("srgb", True)).pixels
    with Image.open(out) as im:
        assert im.mode == "RGBA"
        assert np.array_equal(np.asarray(im), expected)


def test_png_compression_trades_bytes_not_pixels(tmp_path):
    path = tmp_path / "s.yaml"
    path.write_text(BASE + FRAMES["plain"] + "\n")
    sizes, pixels = {}, {}
    for level in (0, 1, 9):
        out = tmp_path / f"o{level}.png"
        assert run_cli("render", str(path), "-o", str(out), "--set", f"render.png_compression={level}") == 0
        sizes[level] = out.stat().st_size
        with Image.open(out) as im:
            pixels[level] = np.asarray(im)
    assert sizes[0] > 2 * sizes[1] and sizes[1] > sizes[9]
    assert np.array_equal(pixels[0], pixels[1]) and np.array_equal(pixels[1], pixels[9])
