"""The playground's two halves together: a custom model reading the built-in clock (u_time,
u_frame) and an animated uniform, rendered as a sequence by ``render --frames``: each frame's
pixels are the NumPy value of the model's formula at that frame's time, exactly (EXR floats)."""

from __future__ import annotations

import numpy as np

from lighthouse.output.images import read_exr
from tests.helpers import run_cli

MODEL = """
uniform vec3 u_tint;
vec3 custom_direct(vec3 N, vec3 L, vec3 V, vec3 radiance, vec3 albedo) { return vec3(0.0); }
vec3 custom_ambient(vec3 N, vec3 V, vec3 albedo) {
    return vec3(u_time * 0.25, float(u_frame) * 0.125, 0.0) + u_tint;
}
"""


def test_each_frame_shows_its_clock_and_its_animated_uniform(tmp_path):
    (tmp_path / "model.glsl").write_text(MODEL)
    scene = tmp_path / "s.yaml"
    scene.write_text(
        "time: {fps: 4, frames: 4}\n"
        "animate: [{key: uniforms.u_tint, keys: [[0, [0, 0, 0]], [0.75, [0, 0, 0.6]]]}]\n"
        "uniforms: {u_tint: [0, 0, 0]}\n"
        "objects: [{mesh: cube}]\n"
        "shading: {model: custom, glsl: model.glsl}\n"
        "render: {size: [32, 32], background: [0, 0, 0, 0], format: exr}\n"
    )
    assert run_cli("render", str(scene), "--frames", "0:4", "-o", str(tmp_path / "frames") + "/") == 0
    for k in range(4):
        image = read_exr(tmp_path / "frames" / f"s.{k:04d}.exr")
        covered = image[..., 3] == 1.0
        assert covered.mean() > 0.1
        t = k / 4
        expected = np.array([t * 0.25, k * 0.125, 0.6 * t / 0.75])  # linear ease from 0 to 0.6
        assert np.abs(image[covered][:, :3] - expected).max() < 1e-6, (k, image[covered][0])
