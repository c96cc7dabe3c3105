"""The background is the one colour key that takes an alpha ('#rrggbbaa'): so do its animated
keys, which are read by the colour key's own rule (its name is the key path's last part). Every
other colour key refuses the alpha, animated or not."""

from __future__ import annotations

import pytest

from lighthouse.errors import SceneError
from lighthouse.scene.colours import srgb_to_linear


def test_an_animated_background_takes_an_alpha_in_its_hex_keys():
    from tests.scene.test_animation import frames

    f = frames("animate:\n  - {key: render.background, keys: [[0, '#33669980'], [2, '#33669900']]}\n")
    # Half way: the colour unchanged (both keys share it), alpha halved from 128/255.
    rgb = [srgb_to_linear(v / 255) for v in (0x33, 0x66, 0x99)]
    assert f.at(1.0).scene.render.background == pytest.approx([*rgb, 0.5 * 128 / 255], abs=1e-12)


def test_an_animated_light_colour_refuses_an_alpha():
    from tests.scene.test_animation import frames

    with pytest.raises(SceneError, match=r"animate\[0\]\.keys\[0\]\[1\]: '#ffffff80' is not a colour"):
        frames("animate:\n  - {key: 'lights[0].color', keys: [[0, '#ffffff80'], [2, '#ffffff']]}\n")
