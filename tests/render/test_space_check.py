"""check --spaces as a library call (lighthouse/jobs/space_check.py): the command only prints."""

from __future__ import annotations

from pathlib import Path

from lighthouse.jobs.space_check import compare_spaces

ROOT = Path(__file__).parents[2]


def test_a_rigid_scene_agrees_in_every_space(session):
    report = compare_spaces(session, ROOT / "scenes" / "reference_sphere.yaml", ["render.size=[96, 96]"])
    assert [(p.a, p.b) for p in report.pairs] == [
        ("object", "world"),
        ("eye", "world"),
        ("object", "eye"),
        ("screen", "eye"),
    ]
    assert report.worst <= 1 and report.skewed == () and report.spaces == 4
    assert all(p.largest >= 0 for p in report.pairs)


def test_screen_space_is_compared_single_sample_or_says_why_not(session, tmp_path):
    scene = tmp_path / "s.yaml"
    scene.write_text(
        "objects: [{mesh: sphere, detail: 16}]\nlights: [{type: point, position: [1, 2, 3]}]\n"
        "render: {size: [64, 64], samples: 4}\n"
    )
    screen = compare_spaces(session, scene).pairs[-1]
    assert (screen.a, screen.b) == ("screen", "eye") and 0 <= screen.largest <= 1
    assert "single-sample" in screen.note
    report = compare_spaces(session, scene, ["shading.precision=vertex"])
    screen = report.pairs[-1]
    assert screen.largest == -1 and "not compared" in screen.note and "per-vertex" in screen.note
    assert report.spaces == 3 and report.worst <= 1  # the other three still agree


def test_non_uniform_scale_is_named_where_object_space_goes_wrong(session, tmp_path):
    scene = tmp_path / "s.yaml"
    scene.write_text(
        "objects: [{name: squashed, mesh: sphere, scale: [2, 0.5, 1]}]\n"
        "lights: [{type: point, position: [1, 2, 3]}]\nrender: {size: [96, 96]}\n"
    )
    report = compare_spaces(session, scene)
    assert report.skewed == ("squashed",) and report.worst > 1
    eye_world = next(p for p in report.pairs if (p.a, p.b) == ("eye", "world"))
    assert eye_world.largest <= 1  # world and eye agree: only object space is wrong
