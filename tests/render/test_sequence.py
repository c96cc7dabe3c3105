"""render --frames / --time / --turntable: the frames' files and names, each frame byte-identical
to the still scene rendered with the interpolated value given by --set, programs compiled once,
array tasks' parts, and the options' errors (videos: tests/output/test_video.py)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from tests.helpers import run_cli
from tests.render.sequences import STILL, pixels, render_frame, render_still, write

CASES = [
    # (animate entry, frame, the key, its value at that frame by hand)
    (  # a transform of the parent: forward kinematics carries the arm round
        "  - {key: objects.rig.rotate, keys: [[0, [0, 0, 0]], [2, [0, 90, 0]]]}\n",
        3,
        "objects.rig.rotate",
        "[0, 33.75, 0]",  # 90 * 0.75 / 2
    ),
    (  # smoothstep: at u = 1/4 the weight is 3/16 - 2/64 = 0.15625
        "  - {key: 'lights[0].position', keys: [[0, [2, 2, 3]], [1, [-2, 2, 3]]], ease: smooth}\n",
        1,
        "lights[0].position",
        "[1.375, 2, 3]",  # 2 - 4 * 0.15625
    ),
    (  # step: the first key's colour held until the second key's time
        "  - {key: objects.arm.material.color, keys: [[0, [0.8, 0.8, 0.8]], [1, [0.9, 0.2, 0.1]]], ease: step}\n",
        3,
        "objects.arm.material.color",
        "[0.8, 0.8, 0.8]",
    ),
    (
        "  - {key: objects.arm.material.color, keys: [[0, [0.8, 0.8, 0.8]], [1, [0.9, 0.2, 0.1]]], ease: step}\n",
        5,
        "objects.arm.material.color",
        "[0.9, 0.2, 0.1]",
    ),
    (  # a light's colour, linearly: halfway at 0.5 s
        "  - {key: 'lights[0].color', keys: [[0, [1, 1, 1]], [1, [1, 0.5, 0]]]}\n",
        2,
        "lights[0].color",
        "[1, 0.75, 0.5]",
    ),
    (  # the camera, smooth: u = 3/4 gives 27/16 - 54/64 = 0.84375
        "  - {key: camera.position, keys: [[0, [0, 1.5, 5]], [1, [4, 1.5, 5]]], ease: smooth}\n",
        3,
        "camera.position",
        "[3.375, 1.5, 5]",
    ),
]


@pytest.mark.parametrize(
    "animate, k, key, value",
    CASES,
    ids=["hierarchy", "light-smooth", "step-held", "step-next", "colour", "camera"],
)
def test_frame_k_is_the_still_scene_with_the_value_set(tmp_path, animate, k, key, value):
    scene = write(tmp_path, animate)
    frame = render_frame(scene, k, tmp_path / "frames")
    assert np.array_equal(frame, render_still(tmp_path, key, value))
    first = render_frame(scene, 0, tmp_path / "frames")
    held = value == "[0.8, 0.8, 0.8]"  # step: frame k still shows the first key's value
    assert np.array_equal(frame, first) == held  # else the frame moved: the comparison above can fail


def test_frames_give_the_right_files_and_names(tmp_path, capsys):
    scene = write(tmp_path, "  - {key: objects.rig.rotate, keys: [[0, [0, 0, 0]], [2, [0, 90, 0]]]}\n")
    assert run_cli("render", str(scene), "--frames", "1:8:3", "-o", str(tmp_path / "out")) == 0
    names = ["anim.0001.png", "anim.0004.png", "anim.0007.png"]
    assert [Path(p).name for p in capsys.readouterr().out.split()] == names
    assert sorted(p.name for p in (tmp_path / "out").iterdir()) == names
    assert run_cli("render", str(scene), "--frames", ":", "-o", str(tmp_path / "all"), "--format", "exr") == 0
    assert sorted(p.name for p in (tmp_path / "all").iterdir()) == [f"anim.{k:04d}.exr" for k in range(8)]


def test_time_renders_the_frame_at_those_seconds(tmp_path):
    scene = write(tmp_path, "  - {key: objects.rig.rotate, keys: [[0, [0, 0, 0]], [2, [0, 90, 0]]]}\n")
    assert run_cli("render", str(scene), "--time", "0.75", "-o", str(tmp_path / "t.png")) == 0
    assert np.array_equal(
        pixels(tmp_path / "t.png"), render_still(tmp_path, "objects.rig.rotate", "[0, 33.75, 0]")
    )


def test_the_frames_share_the_programs_compiled_for_the_first(tmp_path):
    from lighthouse.frame import Renderer
    from lighthouse.jobs.sequence import Reporter, frame_shots, render_images
    from lighthouse.output.targets import output_targets
    from lighthouse.scene.load import Frames

    scene = write(tmp_path, "  - {key: 'lights[0].color', keys: [[0, [1, 1, 1]], [2, [1, 0, 0]]]}\n")
    frames = Frames.read(scene)
    written = []
    with Renderer() as session:
        for count in (1, 8):
            shots = frame_shots(frames, f"0:{count}")
            targets = output_targets(f"{tmp_path}/f{count}/", [f"a.{s.number:04d}" for s in shots], None)
            render_images(
                session, shots, targets, Reporter(print, written.append, print, _no_bar), False, False
            )
            if count == 1:
                after_one = dict(session.stats)
        assert session.stats["programs_compiled"] == after_one["programs_compiled"] > 0
        assert session.stats["program_hits"] > after_one["program_hits"]
    assert len(written) == 9


class _no_bar:
    def __init__(self, items, label):
        self.items = items

    def __enter__(self):
        return iter(self.items)

    def __exit__(self, *exc):
        return False


def test_a_turntable_orbits_the_centre_at_constant_distance_and_height(tmp_path, capsys):
    from lighthouse.jobs.sequence import turntable_shots
    from lighthouse.scene.load import Frames
    from lighthouse.scene.resolve import Resources

    scene = tmp_path / "cube.yaml"
    scene.write_text(
        "camera: {position: [0, 1, 4], target: [0, 0, 0]}\nobjects: [{mesh: cube}]\nrender: {size: [32, 32]}\n"
    )
    shots = turntable_shots(Frames.read(scene), 4, Resources())
    cams = [s.build().scene.camera for s in shots]
    # a quarter turn about +Y each frame (the cube's centre is the origin): by hand
    expected = [(0, 1, 4), (4, 1, 0), (0, 1, -4), (-4, 1, 0)]
    assert np.allclose([c.position for c in cams], expected, atol=1e-12)
    assert np.allclose([c.target for c in cams], 0, atol=1e-12)
    assert run_cli("render", str(scene), "--turntable", "4", "-o", str(tmp_path / "t")) == 0
    assert sorted(p.name for p in (tmp_path / "t").iterdir()) == [f"cube.{k:04d}.png" for k in range(4)]


def test_sequence_options_need_a_clock_and_one_scene(tmp_path, capsys):
    still = tmp_path / "still.yaml"
    still.write_text(STILL)
    assert run_cli("render", str(still), "--frames", "0:2", "-o", str(tmp_path / "o")) == 2
    assert capsys.readouterr().err.strip() == (
        f"error: {still}:1:1: time: --frames needs the scene's time: (e.g. time: {{fps: 24, duration: 2}})"
    )
    assert run_cli("render", str(still), str(still), "--turntable", "3") == 2
    assert "--turntable renders one scene, not 2" in capsys.readouterr().err
    assert run_cli("render", str(still), "--frames", "3:1") == 2
    assert "END (1) is excluded and must be greater than START (3)" in capsys.readouterr().err
    assert not (tmp_path / "o").exists()


def test_array_tasks_split_the_frames_and_a_resumed_sequence_keeps_what_is_done(tmp_path, capsys):
    scene = write(tmp_path, "  - {key: objects.rig.rotate, keys: [[0, [0, 0, 0]], [2, [0, 90, 0]]]}\n")
    out = tmp_path / "parts"
    parts = []
    for k in range(3):
        assert run_cli("render", str(scene), "--frames", ":", "-o", str(out), "--shard", f"{k}/3") == 0
        parts.append([Path(p).name for p in capsys.readouterr().out.split()])
    assert [len(p) for p in parts] == [3, 3, 2]  # frame i in part i mod 3
    assert (
        sorted(name for part in parts for name in part)
        == sorted(p.name for p in out.iterdir())
        == [f"anim.{k:04d}.png" for k in range(8)]
    )
    stamp = {p.name: p.stat().st_mtime_ns for p in out.iterdir()}
    (out / "anim.0005.png").unlink()
    assert run_cli("render", str(scene), "--frames", ":", "-o", str(out), "--skip-existing") == 0
    kept = [n for n, t in stamp.items() if n != "anim.0005.png" and (out / n).stat().st_mtime_ns == t]
    assert len(kept) == 7 and (out / "anim.0005.png").is_file()


def test_explain_prints_the_first_frame_on_stdout(tmp_path, capsys):
    scene = write(tmp_path, "  - {key: objects.rig.rotate, keys: [[0, [0, 0, 0]], [2, [0, 90, 0]]]}\n")
    assert run_cli("render", str(scene), "--frames", "0:2", "-o", f"{tmp_path}/e/", "--explain") == 0
    captured = capsys.readouterr()
    assert captured.out.count("programs") == 1 and captured.err == ""


def test_an_empty_or_huge_range_is_refused_before_anything_renders(tmp_path, capsys):
    scene = write(tmp_path, "  - {key: objects.rig.rotate, keys: [[0, [0, 0, 0]], [2, [0, 90, 0]]]}\n")
    assert run_cli("render", str(scene), "--frames", "10:", "-o", str(tmp_path / "o")) == 2
    assert capsys.readouterr().err.strip() == "error: --frames 10:: no frames (the scene has 8, from 0 to 7)"
    assert run_cli("render", str(scene), "--frames", "0:1000000", "-o", str(tmp_path / "o")) == 2
    assert "1000000 frames, over the limit of 100000" in capsys.readouterr().err
    assert not (tmp_path / "o").exists()
