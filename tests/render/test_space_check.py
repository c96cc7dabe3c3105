"""check --spaces as a library call (lighthouse/render/space_check.py): the command only prints."""

from __future__ import annotations

from pathlib import Path

from lighthouse.render.space_check import compare_spaces

ROOT = Path(__file__).parents[2]


def test_a_rigid_scene_agrees_in_every_space(session):
    report = compare_spaces(session, ROOT / "scenes" / "reference_sphere.yaml", ["render.size=[96, 96]"])
    assert [(p.a, p.b) for p in report.pairs] == [("object", "world"), ("eye", "world"), ("object", "eye")]
    assert report.worst <= 1 and report.skewed == ()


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
