"""A sequence's ``-o`` and ``--time`` refused before the first frame (issue #22): a video name
that is a folder, a place where no file can be made, a suffix that is neither a video nor a
folder, a time or frame number the GPU cannot take. Each case: exit 2, one error line naming the
option, the tree byte-identical (nothing rendered, no temporary left), and no frame drawn (counted:
a check met after the first frame has drawn at least one).

In process (tests/helpers.run_cli), not through the hostile harness's subprocess: a sequence is
one scene, so there is no batch for it to sit in, and the frames drawn are counted in the process."""

from __future__ import annotations

import os
from pathlib import Path

import pytest

from lighthouse.jobs.sequence import MAX_FRAME_NUMBER
from tests.helpers import run_cli
from tests.render.sequences import STILL

# 240 frames: a target found wrong after the last one (the issue's -o adir.mp4) costs seconds
CLOCK = "time: {fps: 24, duration: 10}\n"
LONG = STILL + CLOCK + "animate:\n  - {key: objects.rig.rotate, keys: [[0, [0, 0, 0]], [10, [0, 360, 0]]]}\n"


def snapshot(folder: Path) -> dict[str, bytes | str]:
    """Every path under ``folder``, hidden ones included, with a file's bytes (a folder or a pipe:
    its kind, a pipe never read)."""
    return {
        str(p.relative_to(folder)): "folder" if p.is_dir() else "pipe" if p.is_fifo() else p.read_bytes()
        for p in folder.rglob("*")
    }


@pytest.fixture
def here(tmp_path, monkeypatch) -> Path:
    monkeypatch.chdir(tmp_path)
    (tmp_path / "anim.yaml").write_text(LONG)
    return tmp_path


def refused(capsys, here: Path, monkeypatch, *args: str) -> str:
    """Run ``render anim.yaml ARGS``: refused with one line, the tree as it was, and no frame drawn
    (counted: a check met after the first frame has drawn one). Returns the line."""
    from lighthouse.frame.renderer import Renderer

    drawn = []
    real_draw = Renderer.draw
    monkeypatch.setattr(
        Renderer, "draw", lambda self, scene, **asked: drawn.append(1) or real_draw(self, scene, **asked)
    )
    before = snapshot(here)
    capsys.readouterr()
    code = run_cli("render", "anim.yaml", *args)
    out, err = capsys.readouterr()
    assert (code, out) == (2, ""), err
    assert len(err.splitlines()) == 1 and err.startswith("error: "), err
    assert snapshot(here) == before
    assert drawn == [], f"{len(drawn)} frames drawn before the refusal"
    return err.strip()


def test_an_existing_folder_named_like_a_video_is_refused_at_once(here, capsys, monkeypatch):
    (here / "adir.mp4").mkdir()
    line = refused(capsys, here, monkeypatch, "--frames", ":", "-o", "adir.mp4")
    assert line == "error: -o adir.mp4: a folder, not a video file (-o adir.mp4/ writes the frames into it)"


@pytest.mark.parametrize("option", [("--frames", ":"), ("--turntable", "36")])
@pytest.mark.parametrize("name", ["v.avi", "v.MKV", "frames.v2"])
def test_a_suffix_that_is_no_video_is_refused_listing_the_videos(here, capsys, monkeypatch, option, name):
    """``-o v.avi`` wrote a folder of PNGs named v.avi; a still's unknown suffix was already an error."""
    line = refused(capsys, here, monkeypatch, *option, "-o", name)
    suffix = Path(name).suffix
    assert (
        line
        == f"error: -o {name}: {suffix} is not a video format (mp4, webm, gif); a folder of frames is -o {name}/"
    )


def test_an_image_name_for_a_sequence_is_refused(here, capsys, monkeypatch):
    line = refused(capsys, here, monkeypatch, "--frames", ":", "-o", "anim.png")
    assert (
        line
        == "error: -o anim.png: a sequence of images is written to a folder (-o anim/) or a video (.mp4, .webm, .gif)"
    )


@pytest.mark.parametrize(
    ("target", "expected"),
    [
        ("afile/v.mp4", "-o afile/v.mp4: afile is not a folder"),  # a file where a folder must be
        ("afile/deeper/v.gif", "-o afile/deeper/v.gif: afile is not a folder"),
        ("afile/frames/", "-o afile/frames/: afile is not a folder"),  # a folder of frames too
        ("afile", "-o afile: a file, not a folder: a sequence of images is written to a folder"),
        ("pipe.mp4", "-o pipe.mp4: a named pipe, not a regular file: "),
        # no file can be made in /proc, whoever runs the test (root ignores permissions)
        ("/proc/lighthouse.mp4", "-o /proc/lighthouse.mp4: cannot write in /proc ("),
    ],
)
def test_a_place_where_no_video_can_be_written_is_refused_at_once(
    here, capsys, monkeypatch, target, expected
):
    (here / "afile").write_bytes(b"a file, kept as it is")
    os.mkfifo(here / "pipe.mp4")
    line = refused(capsys, here, monkeypatch, "--frames", ":", "-o", target)
    assert line.startswith(f"error: {expected}"), line
    assert not Path("/proc/lighthouse.mp4").exists()


@pytest.mark.parametrize(
    ("value", "expected"),
    [
        ("nan", "--time nan: expected a finite number of seconds (within float32)"),
        ("inf", "--time inf: expected a finite number of seconds (within float32)"),
        ("-inf", "--time -inf: expected a finite number of seconds (within float32)"),
        ("1e300", "--time 1e+300: expected a finite number of seconds (within float32)"),
        # 24 fps: frame 2147483648 is one past the int32 u_frame
        (
            str(2**31 / 24),
            f"--time {2**31 / 24:g}: its frame (2147483648 at 24 fps) is outside the 32-bit frame numbers "
            f"(-2147483648 to {MAX_FRAME_NUMBER})",
        ),
    ],
)
def test_a_time_the_gpu_cannot_take_is_one_error_line(here, capsys, monkeypatch, value, expected):
    """``--time nan`` and ``--time inf`` were internal errors (exit 1)."""
    assert refused(capsys, here, monkeypatch, "--time", value, "-o", "t.png") == f"error: {expected}"


@pytest.mark.parametrize(
    ("frames", "shown"),
    [
        (f"{MAX_FRAME_NUMBER + 1}:{MAX_FRAME_NUMBER + 2}", "2147483648:2147483649"),
        ("9" * 30 + ":", "9" * 30 + ":"),
        ("9" * 5000 + ":", "9" * 79 + "… (5001 characters)"),  # past int()'s 4300 digits, quoted cut
    ],
)
def test_a_frame_number_past_the_int32_is_one_error_line(here, capsys, monkeypatch, frames, shown):
    """Frame 2**31 overflowed the shaders' int32 u_frame (an internal error)."""
    line = refused(capsys, here, monkeypatch, "--frames", frames, "-o", "f/")
    assert line == f"error: --frames {shown}: frame numbers are at most {MAX_FRAME_NUMBER}"


def test_the_last_frame_number_and_time_render(here, capsys):
    """The bounds are the limits, not short of them: frame 2**31 - 1 renders, by number and by time."""
    assert (
        run_cli("render", "anim.yaml", "--frames", f"{MAX_FRAME_NUMBER}:{MAX_FRAME_NUMBER + 1}", "-o", "f/")
        == 0
    )
    assert run_cli("render", "anim.yaml", "--time", str((MAX_FRAME_NUMBER + 0.5) / 24), "-o", "t.png") == 0
    assert capsys.readouterr().out.split() == [f"f/anim.{MAX_FRAME_NUMBER}.png", "t.png"]


def test_folders_of_frames_are_what_the_readme_says(here, capsys):
    """A trailing slash, an existing folder (whatever its name) and a name without a suffix are
    folders of frames; a trailing slash makes even a video's name one."""
    (here / "old.png").mkdir()
    (here / "clip.mp4").mkdir()
    for target in ("new", "old.png", "clip.mp4/", "made/"):
        assert run_cli("render", "anim.yaml", "--frames", "0:2", "-o", target) == 0, capsys.readouterr().err
        assert sorted(p.name for p in (here / target).iterdir()) == ["anim.0000.png", "anim.0001.png"]
    assert run_cli("render", "anim.yaml", "--frames", "0:2", "-o", "clip.webm") == 0
    assert (here / "clip.webm").is_file()
