"""render --frames / --time / --turntable: the frames' files and names, each frame byte-identical
to the still scene rendered with the interpolated value given by --set, programs compiled once,
and videos that decode to the frames asked for (PyAV, Pillow), written atomically."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from lighthouse.scene.resolve import resolve
from tests.helpers import run_cli

# frame k is at k / 4 s; the still is the same scene without time: and animate:
STILL = """\
camera: {position: [0, 1.5, 5], target: [0, 0, 0], fov: 40}
lights: [{type: point, position: [2, 2, 3], color: [1, 1, 1]}]
objects:
  - {name: rig, mesh: null, rotate: [0, 0, 0]}
  - {name: arm, mesh: cube, parent: rig, translate: [1, 0, 0], scale: 0.6, material: {color: [0.8, 0.8, 0.8]}}
  - {name: ball, mesh: sphere, translate: [-1, 0, 0], scale: 0.7}
render: {size: [48, 32]}
"""
CLOCK = "time: {fps: 4, duration: 2}\n"


def pixels(path: Path) -> np.ndarray:
    with Image.open(path) as im:
        return np.asarray(im.convert("RGB"))


def write(tmp_path: Path, animate: str, name: str = "anim") -> Path:
    path = tmp_path / f"{name}.yaml"
    path.write_text(STILL + CLOCK + "animate:\n" + animate)
    return path


def render_frame(scene: Path, k: int, out: Path) -> np.ndarray:
    assert run_cli("render", str(scene), "--frames", f"{k}:{k + 1}", "-o", f"{out}/") == 0
    return pixels(out / f"{scene.stem}.{k:04d}.png")


def render_still(tmp_path: Path, key: str, value: str) -> np.ndarray:
    still = tmp_path / "still.yaml"
    still.write_text(STILL)
    out = tmp_path / "still.png"
    assert run_cli("render", str(still), "--set", f"{key}={value}", "-o", str(out)) == 0
    return pixels(out)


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
    from lighthouse.output.targets import output_targets
    from lighthouse.render import Session
    from lighthouse.render.sequence import Reporter, frame_shots, render_images
    from lighthouse.scene.load import Frames

    scene = write(tmp_path, "  - {key: 'lights[0].color', keys: [[0, [1, 1, 1]], [2, [1, 0, 0]]]}\n")
    frames = Frames.read(scene)
    written = []
    with Session() as session:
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


@pytest.mark.parametrize("suffix", [".mp4", ".webm"])
def test_a_video_decodes_to_the_frames_at_the_fps_and_size(tmp_path, suffix):
    import av

    scene = write(tmp_path, "  - {key: objects.rig.rotate, keys: [[0, [0, 0, 0]], [2, [0, 90, 0]]]}\n")
    out = tmp_path / f"turn{suffix}"
    assert run_cli("render", str(scene), "--frames", ":", "-o", str(out)) == 0
    with av.open(str(out)) as container:
        stream = container.streams.video[0]
        decoded = [f.to_ndarray(format="rgb24") for f in container.decode(stream)]
        assert stream.average_rate == 4 and (stream.width, stream.height) == (48, 32)
    assert len(decoded) == 8
    frame3 = render_frame(scene, 3, tmp_path / "frames")
    # lossy (crf 18, 4:2:0 chroma): the frame's picture, on average within a few 8-bit steps
    assert np.abs(decoded[3].astype(int) - frame3).mean() < 4
    assert np.abs(decoded[0].astype(int) - frame3).mean() > np.abs(decoded[3].astype(int) - frame3).mean()
    assert [p.name for p in tmp_path.iterdir() if p.name.startswith(".")] == []  # no temporary left


def test_a_gif_has_the_frames_and_their_delays(tmp_path):
    scene = write(tmp_path, "  - {key: objects.rig.rotate, keys: [[0, [0, 0, 0]], [2, [0, 90, 0]]]}\n")
    out = tmp_path / "turn.gif"
    assert run_cli("render", str(scene), "--frames", "0:6", "-o", str(out)) == 0
    with Image.open(out) as im:
        assert im.n_frames == 6 and im.size == (48, 32)
        delays = []
        for i in range(im.n_frames):
            im.seek(i)
            delays.append(im.info["duration"])
    assert delays == [250] * 6  # 1/4 s: 25 hundredths, the GIF's unit


def test_a_failed_frame_leaves_no_video_and_the_old_one_untouched(tmp_path, capsys):
    # the direction passes through zero at 1 s (frame 4): that frame's scene is refused
    scene = write(tmp_path, "  - {key: 'lights[0].position', keys: [[0, [2, 2, 3]], [2, [-2, 2, 3]]]}\n")
    text = scene.read_text().replace(
        "lights: [{type: point, position: [2, 2, 3], color: [1, 1, 1]}]",
        "lights: [{type: spot, position: [2, 2, 3], direction: [1, 0, 0]}]",
    )
    text = text.replace(
        "'lights[0].position', keys: [[0, [2, 2, 3]], [2, [-2, 2, 3]]]",
        "'lights[0].direction', keys: [[0, [1, 0, 0]], [2, [-1, 0, 0]]]",
    )
    scene.write_text(text)
    out = tmp_path / "anim.mp4"
    out.write_bytes(b"the previous video")
    assert run_cli("render", str(scene), "--frames", ":", "-o", str(out)) == 2
    err = capsys.readouterr().err
    assert err.strip() == f"error: {scene}:10:11: lights[0].direction: must not be zero-length"
    assert out.read_bytes() == b"the previous video"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["anim.mp4", "anim.yaml"]


def test_a_turntable_orbits_the_centre_at_constant_distance_and_height(tmp_path, capsys):
    from lighthouse.render.sequence import turntable_shots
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


def test_the_cli_lists_the_video_suffixes_of_the_writer():
    from lighthouse.cli.sequence import VIDEO_SUFFIXES
    from lighthouse.output.video import SUFFIXES

    assert VIDEO_SUFFIXES == SUFFIXES


BALL = """\
time: {fps: 4, duration: 1}
camera: {position: [0, 0, 5], target: [0, 0, 0], fov: 40}
lights: [{type: point, position: [2, 2, 3]}]
objects: [{name: ball, mesh: sphere, detail: 24}]
render: {size: [48, 48]}
animate:
  - {key: objects.ball.translate, keys: [[0, [-0.8, 0, 0]], [1, [0.8, 0, 0]]]}
  - {key: objects.ball.material.color, keys: [[0, [0.9, 0.9, 0.9]], [1, [0.9, 0.1, 0.1]]], ease: smooth}
"""


def test_compare_vary_time_lays_out_the_frames_each_against_its_own_reference(tmp_path, session):
    from lighthouse.metrics import error_stats
    from lighthouse.reference_scene import reference_image
    from lighthouse.render.sweep import sweep
    from lighthouse.scene.load import Frames

    scene = tmp_path / "ball.yaml"
    scene.write_text(BALL)
    result = sweep(session, scene, ["time=0,0.5,1"], [], True, False, None)
    assert [c.settings for c in result.cells.values()] == [{"time": t} for t in ("0", "0.5", "1")]
    for (i,), cell in result.cells.items():
        frame = resolve(Frames.read(scene).at([0, 0.5, 1][i]), session.resources)
        assert np.array_equal(cell.image, session.draw(frame).image)  # the frame at that time
        # against its own reference, within the tessellation's error at detail 24: a few pixels over a step
        assert (
            cell.stats.max_steps <= 3
            and cell.stats.frac_over_step < 0.05
            and cell.stats.coverage_mismatch < 0.005
        )
    first = reference_image(resolve(Frames.read(scene).at(0.0), session.resources))
    last = result.cells[(2,)]
    moved = error_stats(last.image, first.rgba, last.coverage, first.mask)
    assert moved.coverage_mismatch > 0.05  # time 0's reference is not time 1's: each cell had its own


def test_the_api_renders_a_frame_or_a_time(tmp_path):
    import lighthouse

    scene = tmp_path / "ball.yaml"
    scene.write_text(BALL)
    assert run_cli("render", str(scene), "--frames", "3:4", "-o", f"{tmp_path}/f/") == 0
    png = pixels(tmp_path / "f" / "ball.0003.png")
    assert np.array_equal(lighthouse.render(scene, frame=3).rgba8(), png)
    assert np.array_equal(lighthouse.render(str(scene), time=0.75).rgba8(), png)
    assert not np.array_equal(lighthouse.render(scene).rgba8(), png)  # frame 0 differs
    with pytest.raises(lighthouse.SceneError, match=r"time: time= needs the scene's time:"):
        lighthouse.render("objects: [{mesh: sphere}]", time=1)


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


def test_explain_prints_the_first_frame_on_stdout_and_odd_sizes_refuse_mp4(tmp_path, capsys):
    scene = write(tmp_path, "  - {key: objects.rig.rotate, keys: [[0, [0, 0, 0]], [2, [0, 90, 0]]]}\n")
    assert run_cli("render", str(scene), "--frames", "0:2", "-o", f"{tmp_path}/e/", "--explain") == 0
    captured = capsys.readouterr()
    assert captured.out.count("programs") == 1 and captured.err == ""
    assert (
        run_cli("render", str(scene), "--frames", ":", "-o", str(tmp_path / "odd.mp4"), "--size", "47x32")
        == 2
    )
    assert capsys.readouterr().err.strip() == (
        "error: --set render.size: render.size: mp4 video (yuv420p) needs an even width and height, got 47x32"
    )
    assert not (tmp_path / "odd.mp4").exists()


def test_an_empty_or_huge_range_is_refused_before_anything_renders(tmp_path, capsys):
    scene = write(tmp_path, "  - {key: objects.rig.rotate, keys: [[0, [0, 0, 0]], [2, [0, 90, 0]]]}\n")
    assert run_cli("render", str(scene), "--frames", "10:", "-o", str(tmp_path / "o")) == 2
    assert capsys.readouterr().err.strip() == "error: --frames 10:: no frames (the scene has 8, from 0 to 7)"
    assert run_cli("render", str(scene), "--frames", "0:1000000", "-o", str(tmp_path / "o")) == 2
    assert "1000000 frames, over the limit of 100000" in capsys.readouterr().err
    assert not (tmp_path / "o").exists()
