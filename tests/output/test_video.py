"""Videos of a sequence: MP4 and WebM decode (PyAV) to the frames asked for at the scene's fps and
size, near the PNG frames; a GIF has the frames and their delays; a failed frame, a size the
codec cannot take or a disk that fills leaves no video and an old one untouched; the command line
takes every kind of the writer's table. (Targets refused before the first frame:
tests/hostile/test_sequence_targets.py.)"""

from __future__ import annotations

import os
import resource
import signal
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from tests.helpers import run_cli
from tests.render.sequences import render_frame, write

ROOT = Path(__file__).parents[2]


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


def test_a_size_the_codec_cannot_take_is_an_error_at_the_key(tmp_path, capsys):
    scene = write(tmp_path, "  - {key: objects.rig.rotate, keys: [[0, [0, 0, 0]], [2, [0, 90, 0]]]}\n")
    assert (
        run_cli("render", str(scene), "--frames", ":", "-o", str(tmp_path / "odd.mp4"), "--size", "47x32")
        == 2
    )
    assert capsys.readouterr().err.strip() == (
        "error: --set render.size: render.size: mp4 video (yuv420p) needs an even width and height, got 47x32"
    )
    assert not (tmp_path / "odd.mp4").exists()


def test_every_video_of_the_writers_table_is_a_target_and_named_in_the_help(tmp_path):
    """The command line reads the writer's table: a kind added there is taken by -o and listed."""
    from lighthouse.cli import render
    from lighthouse.output.targets import sequence_target
    from lighthouse.output.video import SUFFIXES

    (frames,) = [p for p in render.command.params if p.name == "frames"]
    for suffix in SUFFIXES:
        name = tmp_path / f"v{suffix.upper()}"  # any case, as a still's suffix
        assert sequence_target(str(name)).video == name
        assert suffix in frames.help
    assert sorted(tmp_path.iterdir()) == []  # checking the place leaves nothing in it


FSIZE = 4096  # bytes a file may reach: the 8-frame GIF of 256x192 renders does not fit


def _no_room() -> None:
    signal.signal(signal.SIGXFSZ, signal.SIG_IGN)  # kept across exec: the write fails with EFBIG
    resource.setrlimit(resource.RLIMIT_FSIZE, (FSIZE, FSIZE))


def test_a_video_that_does_not_fit_is_one_error_and_the_old_one_survives(tmp_path):
    """A full disk, made real with RLIMIT_FSIZE (tests/hostile/test_disk_full.py does it for images):
    the place was fine before the first frame, the write fails after; one line, exit 1."""
    scene = write(tmp_path, "  - {key: objects.rig.rotate, keys: [[0, [0, 0, 0]], [2, [0, 90, 0]]]}\n")
    out = tmp_path / "turn.gif"
    out.write_bytes(b"the previous video")
    env = dict(os.environ, PYTHONPATH=os.pathsep.join([str(ROOT), os.environ.get("PYTHONPATH", "")]))
    run = subprocess.run(
        [sys.executable, "-m", "lighthouse", "render", scene.name, "--frames", ":", "-o", out.name]
        + ["--size", "256x192"],
        cwd=tmp_path,
        capture_output=True,
        text=True,
        timeout=120,
        env=env,
        preexec_fn=_no_room,
    )
    assert run.returncode == 1, run.stderr
    assert run.stderr.splitlines() == ["error: turn.gif: cannot write the video: File too large"], run.stderr
    assert out.read_bytes() == b"the previous video"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["anim.yaml", "turn.gif"]  # no temporary left
