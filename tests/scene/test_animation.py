"""time: and animate: as scene keys: values at a time against hand-computed numbers, each frame's
scene equal to the still scene given those values by --set, and bad entries as located errors."""

from __future__ import annotations

import pytest

from lighthouse.errors import SceneError
from lighthouse.scene import eases
from lighthouse.scene.animation import FIXED, why_fixed
from lighthouse.scene.keys import key_rows
from lighthouse.scene.load import Frames, load_scene, scene_from_text
from lighthouse.scene.source import parse_yaml

BASE = """\
time: {fps: 4, duration: 2}
lights: [{type: point, position: [2, 2, 3]}]
objects:
  - {name: rig, mesh: null}
  - {name: arm, mesh: cube, parent: rig, translate: [1, 0, 0], scale: 0.5}
"""


def frames(animate: str, base: str = BASE) -> Frames:
    data, src = parse_yaml(base + animate, "anim.yaml")
    from pathlib import Path

    return Frames(data, src, Path("anim.yaml"))


@pytest.mark.parametrize(
    "keys, ease, t, expected",
    [
        ([(0, 0), (2, 90)], "linear", 0.5, 22.5),  # a quarter of the way: 90 / 4
        ([(0, 0), (2, 90)], "linear", -1, 0),  # held before the first key
        ([(0, 0), (2, 90)], "linear", 3, 90),  # and after the last
        ([(0, 0), (1, 10), (3, 20)], "linear", 2, 15),  # the second interval's middle
        ([(0, 0), (1, 10)], "smooth", 0.25, 1.5625),  # 10 (3/16 - 2/64)
        ([(0, 0), (1, 10)], "smooth", 0.5, 5.0),  # smoothstep is symmetric about the middle
        ([(0, 0), (1, 10)], "smooth", 0.75, 8.4375),  # 10 (27/16 - 54/64)
        ([(0, "a"), (1, "b")], "step", 0.999, "a"),  # held up to the next key
        ([(0, "a"), (1, "b")], "step", 1.0, "b"),  # which takes over at its own time
        ([(0, [0, 0, 0]), (1, [2, 4, 8])], "linear", 0.5, [1, 2, 4]),  # component-wise
        ([(0, [0, 0, 0]), (1, [2, 4, 8])], "smooth", 0.25, [0.3125, 0.625, 1.25]),  # 0.15625 each
    ],
)
def test_values_at_a_time_are_the_hand_computed_ones(keys, ease, t, expected):
    assert eases.value_at(keys, ease, t) == expected


def test_a_key_written_is_its_value_exactly_an_integer_stays_one():
    assert eases.value_at([(0, 3), (1, 5)], "linear", 1.0) == 5 and isinstance(
        eases.value_at([(0, 3), (1, 5)], "linear", 0.0), int
    )


def test_each_frame_holds_the_interpolated_values_of_every_track():
    f = frames(
        "animate:\n"
        "  - {key: objects.rig.rotate, keys: [[0, [0, 0, 0]], [2, [0, 90, 0]]]}\n"
        "  - {key: 'lights[0].color', keys: [[0, [1, 1, 1]], [1, [1, 0, 0]]], ease: smooth}\n"
        "  - {key: objects.arm.scale, keys: [[0, 0.5], [1, 0.75]], ease: step}\n"
    )
    got = [
        (s.objects[0].rotate[1], s.lights[0].color[1], s.objects[1].scale)
        for s in (f.frame(k).scene for k in (0, 1, 3, 4, 9))
    ]
    # frame k is at k / 4 s: rotate 45 k / 4 degrees; green 1 - smoothstep(k / 4); scale steps at 1 s
    assert got == [(0, 1, 0.5), (11.25, 0.84375, 0.5), (33.75, 0.15625, 0.5), (45, 0, 0.75), (90, 0, 0.75)]
    assert (f.frame(3).time, f.frame(3).frame) == (0.75, 3) and f.timeline.frames == 8


def test_frame_k_is_the_still_scene_given_the_value_by_set():
    f = frames(
        "animate:\n  - {key: objects.arm.translate, keys: [[0, [1, 0, 0]], [2, [1, 2, 0]]], ease: smooth}\n"
    )
    still = scene_from_text(
        BASE, "anim.yaml", overrides=["objects.arm.translate=[1, 0.3125, 0]"]
    )  # 2 * 0.15625
    import msgspec

    assert msgspec.structs.replace(f.frame(2).scene, animate=None) == still.scene


def test_a_still_render_of_an_animated_scene_is_its_time_0():
    scene = scene_from_text(
        BASE + "animate:\n  - {key: objects.arm.scale, keys: [[0, 0.25], [1, 2]]}\n"
    ).scene
    assert scene.objects[1].scale == 0.25


def test_time_frames_instead_of_duration():
    f = frames("", BASE.replace("duration: 2", "frames: 5"))
    assert f.timeline.frames == 5 and f.timeline.time_of(5) == 1.25


def _error(animate: str, base: str = BASE) -> str:
    with pytest.raises(SceneError) as exc:
        frames(animate, base)
    return str(exc.value)


# The animate entries start at line 6 (BASE is five lines).
@pytest.mark.parametrize(
    "animate, expected",
    [
        (
            "animate:\n  - {key: objects.arm.mesh, keys: [[0, sphere]], ease: step}\n",
            "anim.yaml:7:11: animate[0].key: objects[1].mesh: objects[].mesh cannot change between frames: "
            "the mesh is built once for every frame",
        ),
        (
            "animate:\n  - {key: objects.arm.shading.model, keys: [[0, phong]], ease: step}\n",
            "anim.yaml:7:11: animate[0].key: objects[1].shading.model: shading.model cannot change between "
            "frames: it is compiled into the programs, which every frame shares",
        ),
        (
            "animate:\n  - {key: render.size, keys: [[0, [8, 8]]]}\n",
            "anim.yaml:7:11: animate[0].key: render.size: render.size cannot change between frames: every "
            "frame of a sequence is the same kind of image",
        ),
        (
            "animate:\n  - {key: objects.arm.material, keys: [[0, {ks: 1}]], ease: step}\n",
            "anim.yaml:7:11: animate[0].key: objects[1].material: it holds objects[].material.albedo_map, which "
            "cannot change between frames (the texture is read once): animate the keys in it",
        ),
        (  # the error --set gives for the same path, located at the entry
            "animate:\n  - {key: objects.hand.rotate, keys: [[0, [0, 0, 0]]]}\n",
            "anim.yaml:7:11: animate[0].key: objects has no item named 'hand' (its items are named 'rig', 'arm')",
        ),
        (
            "animate:\n  - {key: objects.arm.rotat, keys: [[0, [0, 0, 0]]]}\n",
            "anim.yaml:7:11: objects[1].rotat: unknown key 'rotat' (did you mean 'rotate'?)",
        ),
        (
            "animate:\n  - {key: objects.arm.scale, keys: [[1, 1], [0.5, 2]]}\n",
            "anim.yaml:7:46: animate[0].keys[1][0]: t 0.5 comes before 1: keys ascend in t",
        ),
        (
            "animate:\n  - {key: objects.arm.translate, keys: [[0, [0, 0, 0]], [1, [0, 0]]]}\n",
            "anim.yaml:7:61: animate[0].keys[1][1]: 2 numbers where the first key has 3 numbers "
            "(ease: step holds any value)",
        ),
        (  # each shape a key's value can have that an ease cannot take, named as it is
            "animate:\n  - {key: objects.arm.translate, keys: [[0, [0, 0, 0]], [1, 2]]}\n",
            "anim.yaml:7:61: animate[0].keys[1][1]: a number where the first key has 3 numbers "
            "(ease: step holds any value)",
        ),
        (
            "animate:\n  - {key: objects.arm.scale, keys: [[0, 1], [1, abc]]}\n",
            "anim.yaml:7:49: animate[0].keys[1][1]: eases interpolate numbers and lists of numbers, "
            "not str 'abc' (ease: step holds any value)",
        ),
        (
            "animate:\n  - {key: objects.arm.scale, keys: [[0, 1], [1, {a: 1}]]}\n",
            "anim.yaml:7:49: animate[0].keys[1][1]: eases interpolate numbers and lists of numbers, "
            "not a mapping (ease: step holds any value)",
        ),
        (
            "animate:\n  - {key: objects.arm.translate, keys: [[0, [0, 0, 0]], [1, [0, 0, x]]]}\n",
            "anim.yaml:7:61: animate[0].keys[1][1]: eases interpolate numbers and lists of numbers, "
            "not list [0, 0, 'x'] (ease: step holds any value)",
        ),
        (
            "animate:\n  - {key: objects.arm.translate, keys: [[0, [0, 0, 0]], [1, []]]}\n",
            "anim.yaml:7:61: animate[0].keys[1][1]: eases interpolate numbers and lists of numbers, "
            "not list [] (ease: step holds any value)",
        ),
        (  # a number named as one, where the other key holds a list
            "animate:\n  - {key: objects.arm.scale, keys: [[0, 1], [1, [1, 2, 3]]]}\n",
            "anim.yaml:7:49: animate[0].keys[1][1]: 3 numbers where the first key has a number "
            "(ease: step holds any value)",
        ),
        (  # a value shown is cut at 60 characters, so that the line stays one line
            "animate:\n  - {key: objects.arm.scale, keys: [[0, 1], [1, abcdefghijabcdefghijabcdefghijabcdefghijabcdefghijabcdefghijabcdefghijabcdefghij]]}\n",
            "anim.yaml:7:49: animate[0].keys[1][1]: eases interpolate numbers and lists of numbers, "
            "not str 'abcdefghijabcdefghijabcdefghijabcdefghijabcdefghijabcde (ease: step holds any value)",
        ),
        (  # the first key is checked too
            "animate:\n  - {key: objects.arm.scale, keys: [[0, abc], [1, 1]]}\n",
            "anim.yaml:7:41: animate[0].keys[0][1]: eases interpolate numbers and lists of numbers, "
            "not str 'abc' (ease: step holds any value)",
        ),
        (
            "animate:\n  - {key: objects.arm.scale, keys: [[0, [1, 1, 1]], [1, 2]]}\n",
            "anim.yaml:7:57: animate[0].keys[1][1]: a number where the first key has 3 numbers "
            "(ease: step holds any value)",
        ),
        (  # validated as --set validates the value, located at the key's value
            "animate:\n  - {key: 'lights[0].intensity', keys: [[0, 1], [1, -1]]}\n",
            "anim.yaml:7:53: lights[0].intensity: expected a number >= 0, got -1",
        ),
        (
            "animate:\n  - {key: objects.arm.scale, keys: [[0, 1]]}\n  - {key: 'objects[1].scale', keys: [[0, 2]]}\n",
            "anim.yaml:8:11: animate[1].key: objects[1].scale is animated twice (also animate[0])",
        ),
        (
            "animate:\n  - {key: objects.arm.scale, keys: [[0, 1]], ease: bounce}\n",
            "anim.yaml:7:52: animate[0].ease: 'bounce' is not one of linear, smooth, step",
        ),
    ],
)
def test_bad_animate_entries_are_located_errors(animate, expected):
    assert _error(animate) == expected


def test_two_keys_at_one_time_are_a_jump():
    """Keys ascend in t, not strictly: two at one time jump from the first's value to the second's
    (lighthouse/scene/eases.py; tests/handderived/test_eases_by_hand.py works the values)."""
    f = frames("animate:\n  - {key: objects.arm.scale, keys: [[0, 1], [1, 2], [1, 3]]}\n")
    assert len(f.timeline.tracks[0].keys) == 3


def test_animate_needs_a_clock_and_a_clock_one_length():
    assert _error("animate:\n  - {key: objects.arm.scale, keys: [[0, 1]]}\n", BASE.split("\n", 1)[1]) == (
        "anim.yaml:6:3: animate: needs the scene's time: (e.g. time: {fps: 24, duration: 2})"
    )
    assert _error("", BASE.replace("duration: 2", "duration: 2, frames: 3")) == (
        "anim.yaml:1:37: time.frames: give duration or frames, not both"
    )


def test_a_frame_of_a_scene_without_time_is_an_error():
    f = frames("", BASE.split("\n", 1)[1])
    with pytest.raises(SceneError, match=r"anim.yaml:1:1: time: a frame number needs the scene's time:"):
        f.frame(1)


def _pattern(key: str) -> str:
    return key.split(" (")[0]  # a tagged member's mark: lights[].type (point)


def test_every_fixed_key_is_a_key_of_the_model_and_the_rest_can_move():
    keys = {_pattern(k) for k, *_ in key_rows()} | {
        "objects[].parts.<name>.material." + k for k in ("albedo_map", "albedo_wrap", "double_sided")
    }
    assert set(FIXED) - keys == set()
    assert why_fixed(("objects", 0, "translate")) is None and why_fixed(("lights", 2, "color")) is None
    assert why_fixed(("objects", 0, "parts", "wheel", "material", "color")) is None
    assert why_fixed(("objects", 0, "parts", "wheel", "material", "albedo_map")) is not None
    assert why_fixed(("camera",)) is not None and why_fixed(("camera", "position")) is None


def test_the_readme_lists_the_fixed_keys_of_the_table():
    import re
    from pathlib import Path

    readme = (Path(__file__).parents[2] / "docs" / "animation.md").read_text()
    listed = re.search(r"<!-- fixed:start -->(.*?)<!-- fixed:end -->", readme, re.S).group(1)
    assert re.findall(r"`([^`]+)`", listed) == list(FIXED)


def test_the_times_checked_are_bounded():
    keys = ", ".join(f"[{t}, 1]" for t in range(1001))
    assert _error(f"animate:\n  - {{key: objects.arm.scale, keys: [{keys}]}}\n") == (
        "anim.yaml:7:3: animate: 1001 distinct key times, over the limit of 1000"
    )


def test_a_custom_models_file_cannot_move(tmp_path):
    (tmp_path / "m.glsl").write_text("")
    scene = tmp_path / "s.yaml"
    scene.write_text(
        "time: {fps: 4, frames: 4}\n"
        "animate: [{key: shading.glsl, keys: [[0, m.glsl], [1, n.glsl]]}]\n"
        "objects: [{mesh: cube}]\nshading: {model: custom, glsl: m.glsl}\n"
    )
    with pytest.raises(SceneError, match=r"s\.yaml:2:.*shading\.glsl.*compiled into the programs"):
        load_scene(scene)
