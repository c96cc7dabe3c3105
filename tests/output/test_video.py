"""Videos of a sequence: MP4 and WebM decode (PyAV) to the frames asked for at the scene's fps and
size, near the PNG frames; a GIF has the frames and their delays; a failed frame or a size the
codec cannot take leaves no video and an old one untouched."""

from __future__ import annotations

import numpy as np
import pytest
from PIL import Image

from tests.helpers import run_cli
from tests.render.sequences import render_frame, write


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


def test_the_cli_lists_the_video_suffixes_of_the_writer():
    from lighthouse.cli.sequence import VIDEO_SUFFIXES
    from lighthouse.output.video import SUFFIXES

    assert VIDEO_SUFFIXES == SUFFIXES
