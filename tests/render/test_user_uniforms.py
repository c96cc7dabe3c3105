"""uniforms: and the built-ins reach the user's GLSL in every pass that runs it (forward, per vertex,
screen space's lighting pass), exactly: each render is compared with the NumPy value of the same
formula. The bad cases are in tests/scene/invalid/ (uniform_*.yaml); --set ones are here."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest
from PIL import Image

from lighthouse.scene import load_scene, resolve
from tests.helpers import run_cli

# sRGB texels of a 2x2 map; the one at uv (0.25, 0.75) is (200, 100, 50) (row 0 at the top is v = 1).
TEXELS = np.array(
    [[[200, 100, 50, 255], [0, 255, 0, 255]], [[10, 20, 30, 255], [255, 255, 255, 255]]], np.uint8
)

MODEL = """
uniform vec3 u_tint;
uniform sampler2D u_map;
uniform float u_gain = 0.5;  // a default: the scene may leave it out
uniform int u_steps;
uniform bool u_on;
uniform vec2 u_offset;
vec3 custom_direct(vec3 N, vec3 L, vec3 V, vec3 radiance, vec3 albedo) { return vec3(0.0); }
vec3 custom_ambient(vec3 N, vec3 V, vec3 albedo) {
    vec3 texel = texture(u_map, vec2(0.25, 0.75)).rgb;  // a texel's centre: no filtering enters
    return u_tint * texel * u_gain * float(u_steps) * (u_on ? 1.0 : 0.0) + vec3(u_offset, 0.0);
}
"""

# Every built-in, each scaled into [0, 1] so that the 8-bit-free float image shows it exactly.
BUILTINS = """
vec3 custom_direct(vec3 N, vec3 L, vec3 V, vec3 radiance, vec3 albedo) { return vec3(0.0); }
vec3 custom_ambient(vec3 N, vec3 V, vec3 albedo) {
    return vec3(u_time * 0.1 + float(u_frame) * 0.01, u_resolution.x / 1000.0 + u_resolution.y / 1e6,
                u_camera_position.z * 0.05);
}
"""


def srgb_to_linear(c: np.ndarray) -> np.ndarray:
    c = c / 255.0
    return np.where(c <= 0.04045, c / 12.92, ((c + 0.055) / 1.055) ** 2.4)


def write_scene(tmp_path, model: str, space: str, precision: str, uniforms: str) -> object:
    Image.fromarray(TEXELS).save(tmp_path / "map.png")
    (tmp_path / "model.glsl").write_text(model)
    path = tmp_path / "s.yaml"
    path.write_text(
        "camera: {position: [0, 0, 6], target: [0, 0, 0]}\n"
        "lights: [{type: point, position: [1, 2, 3]}]\n"
        "objects: [{name: box, mesh: cube, rotate: [20, 30, 0]}]\n"
        f"shading: {{model: custom, glsl: model.glsl, space: {space}, precision: {precision}}}\n"
        f"{uniforms}"
        "render: {size: [48, 40], background: [0, 0, 0, 0]}\n"
    )
    return path


CASES = [("world", "fragment"), ("eye", "vertex"), ("object", "face"), ("screen", "fragment")]


@pytest.mark.parametrize(("space", "precision"), CASES)
def test_uniforms_reach_the_model_exactly(session, tmp_path, space, precision):
    uniforms = (
        "uniforms: {u_tint: [1, 0.5, 0.25], u_map: map.png, u_steps: 2, u_on: true, u_offset: [0.5, 0.5]}\n"
    )
    path = write_scene(tmp_path, MODEL, space, precision, uniforms)
    # The object's own win over the scene's (u_offset), and a default stands where nothing is given.
    scene = resolve(load_scene(path, ["objects.box.uniforms.u_offset=[0.125, 0.25]"]))
    image = session.render(scene)
    mask = image[..., 3] > 0
    texel = srgb_to_linear(TEXELS[0, 0, :3].astype(np.float64))
    expected = np.array([1, 0.5, 0.25]) * texel * 0.5 * 2 + np.array([0.125, 0.25, 0.0])
    assert mask.sum() > 300
    # The texel's sRGB decoding is the GPU's (llvmpipe's table: 1.5e-3 off the formula measured at
    # 200/255); every other part of the value is exact. Within half a step.
    np.testing.assert_allclose(image[mask][:, :3], np.broadcast_to(expected, (mask.sum(), 3)), atol=2e-3)
    assert np.ptp(image[mask][:, :3], axis=0).max() < 1e-6  # one value over the whole object
    off = session.render(resolve(load_scene(path, ["uniforms.u_on=false", "objects.box.uniforms.u_gain=0"])))
    assert np.abs(off[mask][:, :3] - (0.5, 0.5, 0.0)).max() < 1e-6  # the scene's offset alone


@pytest.mark.parametrize(("space", "precision"), CASES)
def test_builtins_follow_the_scene_time_frame_size_and_camera(session, tmp_path, space, precision):
    scene = resolve(load_scene(write_scene(tmp_path, BUILTINS, space, precision, "")))
    mask = None
    for t, k in ((0.0, 0), (2.5, 7)):
        image = session.render(dataclasses.replace(scene, time=t, frame=k))
        mask = image[..., 3] > 0 if mask is None else mask
        expected = (t * 0.1 + k * 0.01, 48 / 1000 + 40 / 1e6, 6 * 0.05)
        assert mask.sum() > 300
        assert np.abs(image[mask][:, :3] - expected).max() < 1e-6, (t, k)


def test_a_bad_uniform_on_the_command_line_is_located_at_the_option(tmp_path, capsys):
    uniforms = (
        "uniforms: {u_tint: [1, 0.5, 2], u_map: map.png, u_steps: 3, u_on: true, u_offset: [0.5, 0.5]}\n"
    )
    path = write_scene(tmp_path, MODEL, "world", "fragment", uniforms)
    out = str(tmp_path / "o.png")
    cases = {
        "uniforms.u_tint=[1,0]": "--set uniforms.u_tint: uniforms.u_tint: u_tint is a vec3 in model.glsl: "
        "expected a list of 3 numbers, got [1, 0]",
        "uniforms.u_steps=2.5": "--set uniforms.u_steps: uniforms.u_steps: u_steps is an int in model.glsl: "
        "expected an integer, got 2.5",
        "objects.box.uniforms.u_x=2": "--set objects.box.uniforms.u_x: objects[0].uniforms.u_x: u_x is not "
        "declared in model.glsl",
        "uniforms.u_time=1": "--set uniforms.u_time: uniforms.u_time: u_time is a built-in (float: the scene's "
        "time, seconds): lighthouse sets it",
    }
    for assignment, message in cases.items():
        assert run_cli("render", str(path), "-o", out, "--set", assignment) == 2
        assert capsys.readouterr().err.strip() == f"error: {message}"


def test_uniforms_reach_a_shaders_folders_override_too(session, tmp_path):
    """A scene's shaders: folder overriding lib/lambert.glsl with a tint of its own: Lambert times
    the tint, pixel for pixel; left out, the uniform is an error naming the override file."""
    from lighthouse.errors import SceneError
    from lighthouse.shaders import builtin_glsl_dir

    lib = tmp_path / "glsl" / "lib"
    lib.mkdir(parents=True)
    text = (builtin_glsl_dir() / "lib" / "lambert.glsl").read_text()
    old = "max(dot(s.normal, light.direction), 0.0);"
    assert old in text
    (lib / "lambert.glsl").write_text("uniform vec3 u_tint;\n" + text.replace(old, old[:-1] + " * u_tint;"))
    path = tmp_path / "s.yaml"
    body = (
        "lights: [{type: directional, direction: [-1, -1, -1]}, {type: point, position: [1, 2, 3]}]\n"
        "objects: [{mesh: sphere, detail: 16}]\n"
        "shading: {model: lambert}\n"
        "render: {size: [48, 48], background: [0, 0, 0, 0]}\n"
    )
    path.write_text(body + "shaders: glsl\nuniforms: {u_tint: [0.5, 1, 0.25]}\n")
    tinted = session.render(resolve(load_scene(path)))
    (tmp_path / "plain.yaml").write_text(body)
    plain = session.render(resolve(load_scene(tmp_path / "plain.yaml")))
    mask = plain[..., 3] > 0
    assert plain[mask][:, :3].max() > 0.3
    np.testing.assert_allclose(tinted[mask][:, :3], plain[mask][:, :3] * (0.5, 1, 0.25), atol=2e-6)
    path.write_text(body + "shaders: glsl\n")
    with pytest.raises(SceneError, match=r"glsl/lib/lambert\.glsl declares uniform vec3 u_tint, which"):
        session.render(resolve(load_scene(path)))
