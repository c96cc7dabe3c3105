"""Colours as people write them (issue #25): '#rrggbb' read as sRGB into linear RGB, worked here
by hand; anything else a colour key holds as a string is one line saying what a colour is; a
colour in 0-255 values renders (it is valid) with a located warning, an error under --strict."""

from __future__ import annotations

import pytest

from lighthouse.cli import main
from lighthouse.errors import SceneError
from lighthouse.scene import resolve, scene_from_text

# '#e64d33' is (230, 77, 51) / 255 = (0.90196, 0.30196, 0.2) in sRGB; by the sRGB curve,
# ((c + 0.055) / 1.055) ** 2.4: 0.90707 ** 2.4 = 0.7913, 0.33835 ** 2.4 = 0.07418,
# 0.24171 ** 2.4 = 0.03310.
HAND = (0.7913, 0.07418, 0.03310)


def test_a_hex_colour_is_srgb_made_linear():
    scene = scene_from_text("objects: [{mesh: sphere, material: {color: '#e64d33'}}]\n").scene
    assert scene.objects[0].material.color == pytest.approx(HAND, abs=2e-4)


def test_every_colour_key_takes_one():
    text = (
        "lights: [{type: point, color: '#ffffff'}]\n"
        "objects: [{mesh: sphere, outline: {method: hull, color: '#000000'}}]\n"
        "shading: {model: gooch, gooch: {cool: '#0000ff', warm: '#FFFF00'}}\n"
        "render: {background: '#ffffff80'}\n"
    )
    s = scene_from_text(text).scene
    assert s.lights[0].color == pytest.approx((1, 1, 1)) and s.objects[0].outline.color == (0, 0, 0)
    assert s.shading.gooch.cool == pytest.approx((0, 0, 1)) and s.shading.gooch.warm == pytest.approx(
        (1, 1, 0)
    )
    assert s.render.background == pytest.approx([1, 1, 1, 128 / 255])  # alpha as given, not a colour


def test_an_override_takes_one_too():
    s = scene_from_text(
        "objects: [{mesh: sphere}]\n", overrides=["objects[0].material.color='#e64d33'"]
    ).scene
    assert s.objects[0].material.color == pytest.approx(HAND, abs=2e-4)


@pytest.mark.parametrize("value", ["red", "#12345", "#e64d33ff"])
def test_another_string_says_what_a_colour_is(value):
    with pytest.raises(SceneError) as info:
        scene_from_text(f"objects: [{{mesh: sphere, material: {{color: '{value}'}}}}]\n", name="s.yaml")
    assert str(info.value) == (
        f"s.yaml:1:44: objects[0].material.color: '{value}' is not a colour: a colour is [r, g, b] in "
        "linear RGB, each from 0 to 1, or '#rrggbb' (sRGB)"
    )


def test_uniforms_are_never_read_as_colours():
    """A uniform is the user's name and value: one called color is neither warned about nor read
    as a hex colour (a string there is an image path)."""
    text = "objects: [{mesh: sphere, uniforms: {color: [200, 100, 50]}}]\nuniforms: {warm: '#ff0000.png'}\n"
    file = scene_from_text(text)
    assert not file.advice and file.scene.uniforms["warm"] == "#ff0000.png"


BYTES = "objects: [{mesh: sphere, material: {color: [230, 77, 51]}}]\n"
WARNING = (
    "b.yaml:1:44: objects[0].material.color: [230, 77, 51] looks like 0-255 values, but a colour is "
    "[r, g, b] in linear RGB, each from 0 to 1, or '#rrggbb' (sRGB): [0.902, 0.302, 0.2] is these "
    "values over 255 (linear), '#e64d33' the same numbers as sRGB"
)


def test_a_colour_in_bytes_is_a_located_warning():
    assert resolve(scene_from_text(BYTES, name="b.yaml")).warnings[0] == WARNING


@pytest.mark.parametrize("value", ["[2, 2, 2]", "[0.5, 3.0, 1]", "[1, 1, 1]", "[0, 0, 0]", "[300, 0, 0]"])
def test_a_bright_light_or_an_hdr_value_is_not_warned_about(value):
    """Two is a light twice as bright, written so; fractions are not bytes; nor is 300."""
    scene = resolve(
        scene_from_text(f"lights: [{{type: point, color: {value}}}]\nobjects: [{{mesh: sphere}}]\n")
    )
    assert not scene.warnings


def test_strict_makes_it_the_scenes_error(tmp_path, capsys):
    path = tmp_path / "b.yaml"
    path.write_text(BYTES)
    with pytest.raises(SystemExit) as info:
        main(["render", str(path), "-o", str(tmp_path / "b.png")])
    assert info.value.code == 0 and "looks like 0-255 values" in capsys.readouterr().err
    with pytest.raises(SystemExit) as info:
        main(["render", str(path), "-o", str(tmp_path / "s.png"), "--strict"])
    err = capsys.readouterr().err
    assert info.value.code == 2 and err.count("\n") == 1 and err.rstrip().endswith("(--strict)")
    assert not (tmp_path / "s.png").exists()


def test_an_animated_colour_takes_hex_keys_and_eases_in_linear_rgb():
    from tests.scene.test_animation import frames

    f = frames(
        "animate:\n"
        "  - {key: 'objects.arm.material.color', keys: [[0, '#e64d33'], [2, '#000000']]}\n"
        "  - {key: 'lights[0].color', keys: [[0, [1, 1, 1]], [2, '#ffffff']]}\n"
    )
    # A quarter of the way (t 0.5 of 2): 3/4 of each linear component, not of the sRGB ones.
    arm = f.at(0.5).scene.objects[1]
    assert arm.material.color == pytest.approx([0.75 * c for c in HAND], abs=2e-4)
    assert f.at(0.5).scene.lights[0].color == pytest.approx((1, 1, 1))


def test_an_animated_colour_key_that_is_not_a_colour_says_what_one_is():
    from tests.scene.test_animation import frames

    with pytest.raises(SceneError) as exc:
        frames("animate:\n  - {key: 'objects.arm.material.color', keys: [[0, '#e64d33'], [2, red]]}\n")
    assert str(exc.value).endswith(
        "animate[0].keys[1][1]: 'red' is not a colour: a colour is [r, g, b] in linear RGB, "
        "each from 0 to 1, or '#rrggbb' (sRGB)"
    )
    assert str(exc.value).startswith("anim.yaml:7:")
    with pytest.raises(SceneError, match="eases interpolate numbers and lists of numbers, not str '#e64d33'"):
        frames("animate:\n  - {key: 'objects.arm.translate', keys: [[0, '#e64d33'], [2, [0, 0, 0]]]}\n")
