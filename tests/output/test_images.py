"""PNG and EXR output: float values round-trip through EXR, PNG bytes are reproducible and say how
they were made, sRGB encoding is the exact transfer function, alpha where the background is clear."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
from PIL import Image

from lighthouse.output.encode import linear_to_srgb, srgb_to_linear, to_8bit
from lighthouse.output.images import read_exr
from lighthouse.scene import load_scene, resolve
from tests.helpers import run_cli

SCENES = Path(__file__).parents[2] / "scenes"


def test_exr_round_trips_the_float_render(session, tmp_path):
    scene_path = SCENES / "phong_sphere.yaml"
    out = tmp_path / "ball.exr"
    assert run_cli("render", str(scene_path), "-o", str(out), "--size", "96x64") == 0
    expected = session.render(resolve(load_scene(scene_path, ["render.size=[96, 64]"])))
    got = read_exr(out)
    assert got.shape == (64, 96, 4) and got.dtype == np.float32
    np.testing.assert_array_equal(got, expected)  # bit for bit: float32 linear, no encoding
    assert expected[..., :3].max() > 1.0  # the highlight exceeds 1: EXR keeps what PNG clips


def test_png_is_reproducible_and_carries_its_settings(tmp_path):
    a, b = tmp_path / "a.png", tmp_path / "b.png"
    for out in (a, b):
        assert run_cli("render", str(SCENES / "minimal.yaml"), "-o", str(out), "--size", "64x64") == 0
    assert a.read_bytes() == b.read_bytes()
    info = Image.open(a).info
    assert info["Software"].startswith("lighthouse ")
    settings = json.loads(info["lighthouse:scene"])
    assert settings["render"]["size"] == [64, 64] and settings["objects"][0]["mesh"] == "sphere"


def test_transparent_background_writes_rgba_and_linear_encoding_writes_raw_values(tmp_path):
    out = tmp_path / "clear.png"
    assert (
        run_cli(
            "render",
            str(SCENES / "minimal.yaml"),
            "-o",
            str(out),
            "--size",
            "32x32",
            "--set",
            "render.background=[0, 0, 0, 0]",
            "--set",
            "render.encoding=linear",
        )
        == 0
    )
    img = np.asarray(Image.open(out))
    assert img.shape == (32, 32, 4)
    assert img[0, 0, 3] == 0 and img[16, 16, 3] == 255


def test_srgb_encoding_is_the_exact_transfer_function():
    x = np.linspace(0, 1, 1001)
    np.testing.assert_allclose(srgb_to_linear(linear_to_srgb(x)), x, atol=1e-12)
    assert linear_to_srgb(np.array([0.0031308]))[0] == 12.92 * 0.0031308
    assert to_8bit(np.array([[[0.5, 0.5, 0.5, 1.0]]]))[0, 0, 0] == 188  # 0.5 linear is 188 in sRGB
    assert to_8bit(np.array([[[np.nan, 2.0, -1.0, 1.0]]]), "linear").tolist() == [[[0, 255, 0]]]


def test_format_follows_the_output_suffix(tmp_path):
    out = tmp_path / "x.exr"
    assert run_cli("render", str(SCENES / "minimal.yaml"), "-o", str(out), "--size", "16x16") == 0
    assert out.read_bytes()[:4] == b"\x76\x2f\x31\x01"  # the OpenEXR magic number
