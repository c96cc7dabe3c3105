"""shading.model: custom: a Lambert and a Blinn-Phong written as custom models (tests/render/data/)
light every precision and space, with each light type, as the built-in models they reimplement do,
within one 8-bit step; and the file's own terms are what lights (an exact NumPy colour)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from lighthouse.scene import resolve, scene_from_text
from tests.helpers import STEP

DATA = Path(__file__).parent / "data"

LIGHTS = {
    "point": "{type: point, position: [2, 3, 3], attenuation: [1, 0.1, 0.02]}",
    "directional": "{type: directional, direction: [1, -1, -0.5], intensity: 0.8}",
    "spot": "{type: spot, position: [-1, 3, 2], direction: [1, -3, -2], inner: 15, outer: 30, intensity: 2}",
}

SCENE = """
camera: {{position: [1, 2, 6], target: [0, 0.3, 0], fov: 40}}
lights: [{light}]
objects:
  - {{name: rig, mesh: null, rotate: [10, 35, -5], scale: 1.3}}
  - {{name: ball, parent: rig, mesh: sphere, detail: 24, translate: [0.3, 0, 0]}}
  - {{name: floor, mesh: plane, detail: 4, translate: [0, -1.2, 0], scale: 3}}
material: {{}}
shading: {{model: {model}, precision: {precision}, space: {space}{glsl}}}
render: {{size: [128, 96]}}
""".replace("material: {{}}\n", "")

CASES = [(p, s) for p in ("vertex", "face", "fragment") for s in ("object", "world", "eye", "screen")]
CASES.remove(("vertex", "screen"))  # refused by validation: Gouraud colours exist before screen space


def render(session, model: str, precision: str, space: str, light: str, glsl: str = ""):
    text = SCENE.format(model=model, precision=precision, space=space, light=LIGHTS[light], glsl=glsl)
    return session.render(resolve(scene_from_text(text)))


@pytest.mark.parametrize("light", list(LIGHTS))
@pytest.mark.parametrize(("precision", "space"), CASES)
@pytest.mark.parametrize(
    ("builtin", "file"), [("lambert", "custom_lambert"), ("blinn-phong", "custom_blinn_phong")]
)
def test_custom_reimplementation_equals_builtin(session, builtin, file, precision, space, light):
    expected = render(session, builtin, precision, space, light)
    glsl = f", glsl: {DATA / (file + '.glsl')}"
    actual = render(session, "custom", precision, space, light, glsl)
    assert expected[..., :3].max() > 0.3  # lit: the agreement is not of two black images
    worst = float(np.abs(actual - expected).max())
    assert worst <= STEP, f"{file} vs {builtin}: {worst / STEP:.2f} steps"


def test_the_files_terms_are_what_lights(session, tmp_path):
    """A model whose direct term is a constant per light and whose ambient is a constant: every
    covered pixel is exactly their sum (two directional lights, so no attenuation enters)."""
    f = tmp_path / "flat.glsl"
    f.write_text(
        "vec3 custom_direct(vec3 N, vec3 L, vec3 V, vec3 radiance, vec3 albedo) { return 0.25 * radiance; }\n"
        "vec3 custom_ambient(vec3 N, vec3 V, vec3 albedo) { return albedo * vec3(0.5, 0.25, 1.0); }\n"
    )
    for space, precision in (("world", "fragment"), ("eye", "vertex"), ("screen", "face")):
        text = f"""
lights:
  - {{type: directional, direction: [0, -1, 0], color: [1, 0.5, 0.25]}}
  - {{type: directional, direction: [1, 0, 0], intensity: 2}}
objects: [{{mesh: cube, material: {{color: [0.4, 0.6, 0.8]}}}}]
shading: {{model: custom, glsl: {f}, space: {space}, precision: {precision}}}
render: {{size: [64, 64], background: [0, 0, 0, 0]}}
"""
        image = session.render(resolve(scene_from_text(text, str(tmp_path / "s.yaml"))))
        mask = image[..., 3] > 0
        expected = 0.25 * (np.array([1, 0.5, 0.25]) + 2.0) + np.array([0.4, 0.6, 0.8]) * (0.5, 0.25, 1.0)
        assert mask.sum() > 500
        # Screen space stores the albedo in the geometry buffer at half precision (2e-4 measured).
        assert np.abs(image[mask][:, :3] - expected).max() < (1e-3 if space == "screen" else 1e-5), space


def test_explain_names_the_model_its_file_and_uniforms():
    from lighthouse.frame.explain import explain
    from lighthouse.scene import load_scene

    root = Path(__file__).parents[2]
    lines = explain(resolve(load_scene(root / "scenes" / "custom_rim.yaml")))
    ball = next(ln for ln in lines if ln.startswith("    ball: "))
    teapot = next(ln for ln in lines if ln.startswith("    teapot: "))
    assert "custom (your GLSL: custom_rim.glsl; uniforms u_rim_power)" in ball
    assert "uniforms u_rim_power, u_rim_color" in teapot
    assert any("MODEL_CUSTOM" in ln and "CUSTOM_MODEL_FILE=h" in ln for ln in lines)
