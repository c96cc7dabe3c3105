"""An outline in the opaque background's colour (the defaults: both black) is a located warning,
once per place it is written, and it is true: that outline does not change the image."""

from __future__ import annotations

import numpy as np

from lighthouse.scene import resolve, scene_from_text
from tests.helpers import STEP

SCENE = """\
camera: {{position: [0, 0, 4]}}
objects:
  - {{name: ball, mesh: sphere, detail: 24}}
  - {{name: cube, mesh: cube, translate: [1.6, 0, 0]{own}}}
outline: {outline}
render: {{size: [64, 48]{render}}}
"""


def warnings(outline="{method: hull, width: 3}", own="", render="") -> list[str]:
    return list(resolve(scene_from_text(SCENE.format(outline=outline, own=own, render=render))).warnings)


def test_the_default_hull_on_the_default_background_warns_once_located_at_the_outline():
    (w,) = warnings()
    assert w.startswith("<scene>:5:10: outline.color [0, 0, 0] equals render.background: a hull outline")
    assert "the outline of ball, cube does not show" in w and w.endswith("change one of them")


def test_an_objects_own_outline_is_located_at_it_and_the_scenes_names_the_rest():
    own = ", outline: {method: wireframe, color: [0, 0, 0]}"
    scene_w, own_w = warnings(own=own)
    assert (
        scene_w.startswith("<scene>:5:10: outline.color") and "the outline of ball does not show" in scene_w
    )
    assert own_w.startswith(
        "<scene>:4:90: objects[1].outline.color [0, 0, 0] equals render.background: a wireframe"
    )


def test_no_warning_for_another_colour_a_transparent_background_or_no_outline():
    assert warnings("{method: hull, color: [0, 0, 0.01]}") == []
    assert warnings(render=", background: [0, 0, 0, 0]") == []  # the PNG's alpha shows the outline
    assert warnings(render=", background: [0.2, 0.3, 0.4]") == []
    assert warnings("{method: none}") == []
    # Compared as stored (linear): the same numbers, however they were written.
    (w,) = warnings("{method: hull, color: [0.5, 0.25, 1]}", render=", background: [0.5, 0.25, 1.0, 1]")
    assert "outline.color [0.5, 0.25, 1] equals render.background" in w


def test_sobel_and_canny_in_the_background_colour_lose_the_outer_half_of_their_lines():
    for method in ("sobel", "canny"):
        (w,) = warnings(f"{{method: {method}}}")
        assert w.startswith("<scene>:5:10: outline.color [0, 0, 0] equals render.background: the outer half")
        assert f"{method} lines" in w


def test_the_warning_is_true_the_outline_leaves_the_image_unchanged(session):
    def image(outline: str, background: str) -> np.ndarray:
        text = SCENE.format(outline=outline, own="", render=f", background: {background}")
        return np.array(session.render(resolve(scene_from_text(text))))

    black = image("{method: hull, width: 3}", "[0, 0, 0]")
    assert np.abs(black - image("{method: none}", "[0, 0, 0]")).max() <= STEP / 2
    # On another background the same outline shows: a ring of pixels around each object.
    white = image("{method: hull, width: 3}", "[1, 1, 1]")
    ring = np.abs(white - image("{method: none}", "[1, 1, 1]")).max(-1) > 0.5
    assert ring.sum() > 100
