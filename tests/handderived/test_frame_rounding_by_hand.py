"""Frame numbers and counts at times and rates that binary floats do not hold exactly
(lighthouse/scene/animation.py Timeline.frame_of and time_of, read_timeline's count): frame k is
at k / fps seconds and time t falls in frame floor(t fps) (model.Time), a duration lasts
round(duration fps) frames. Each expectation is worked out here from the decimal numbers; the
products that land a hair below a whole number in binary (7.999999999999999 for eight steps of
0.1 s at 10 fps, 60.99999999999999 for frame 61 at 29.97 fps) are where floor alone goes wrong.
"""

from __future__ import annotations

from pathlib import Path

import pytest

from lighthouse.jobs.sequence import time_shot
from lighthouse.scene.load import Frames
from lighthouse.scene.source import parse_yaml


def frames(time: str) -> Frames:
    data, src = parse_yaml(f"time: {time}\nobjects: [{{mesh: sphere}}]\n", "clock.yaml")
    return Frames(data, src, Path("clock.yaml"))


def test_2_3_seconds_at_10_fps_is_frame_23_of_23():
    f = frames("{fps: 10, duration: 2.3}")
    assert f.timeline.frames == 23  # round(2.3 x 10)
    assert f.timeline.frame_of(2.3) == 23  # the first instant of frame 23 (2.3 = 23 / 10)
    assert f.timeline.frame_of(2.35) == 23 and f.timeline.frame_of(2.2999) == 22
    assert f.timeline.time_of(23) == 2.3
    assert f.at(2.3).frame == 23 and time_shot(f, 2.3).number == 23  # as --time 2.3 names it


def test_a_clock_of_0_1_second_steps_is_in_frame_k_after_k_steps():
    """Ten thousand steps of 0.1 s added up (a live clock, a loop): after k steps it is frame k at
    10 fps, though the sum drifts (eight steps: 0.7999999999999999 s, x 10 = 7.999999999999999;
    10^4 steps: 1000.0000000001588 s)."""
    timeline = frames("{fps: 10}").timeline
    t = 0.0
    for k in range(1, 10001):
        t += 0.1
        assert timeline.frame_of(t) == k, (k, t)
    assert sum([0.1] * 8) * 10 < 8  # the hazard is real in binary


@pytest.mark.parametrize("fps", ["29.97", "30000/1001", "23.976", "59.94", "25", "24", "7"])
def test_every_frame_starts_in_its_own_frame(fps):
    """frame_of(time_of(k)) = k for the first 200 000 frames (over 1.8 hours at 29.97): at 29.97 fps,
    61 / 29.97 x 29.97 = 60.99999999999999 in binary."""
    if "/" in fps:
        num, den = fps.split("/")
        fps = repr(int(num) / int(den))
    timeline = frames(f"{{fps: {fps}}}").timeline
    bad = [k for k in range(200_000) if timeline.frame_of(timeline.time_of(k)) != k]
    assert bad == []
    # And up to the last frame number the shaders take (int32): an absolute epsilon of 1e-9 named
    # frame k - 1 from k = 2.5e7 at 23.976 fps; every 9973rd frame from there, and the last ones.
    high = [*range(2**24, 2**31 - 1, 2**31 // 9973), *range(2**31 - 100, 2**31)]
    assert [k for k in high if timeline.frame_of(timeline.time_of(k)) != k] == []
    if fps == "29.97":
        assert 61 / 29.97 * 29.97 < 61 and timeline.frame_of(61 / 29.97) == 61


@pytest.mark.parametrize(
    ("duration", "fps", "count"),
    [
        (2.3, 10, 23),  # 23.0
        (0.7, 10, 7),
        (0.1, 30, 3),
        (1.001, 29.97, 30),  # 29.99997: thirty frames of 1 / 29.97 s are 1.001001 s
        (10.01, 29.97, 300),  # 299.9997
        (60, 29.97, 1798),  # 1798.2: the last 0.2 of a frame is not a frame
        (1, 29.97, 30),  # 29.97
        (0.04, 24, 1),  # 0.96
    ],
)
def test_a_duration_lasts_round_duration_times_fps_frames(duration, fps, count):
    assert frames(f"{{fps: {fps}, duration: {duration}}}").timeline.frames == count


def test_a_time_just_before_a_frame_is_still_the_one_before():
    """The allowance for binary rounding is far below a frame: a microsecond before frame 1000 at
    1000 fps (a thousandth of a frame) is frame 999, and at 10 fps 0.0999999 s is frame 0."""
    assert frames("{fps: 1000}").timeline.frame_of(1.0 - 1e-6) == 999
    assert frames("{fps: 10}").timeline.frame_of(0.0999999) == 0
    assert frames("{fps: 10}").timeline.frame_of(-0.05) == -1  # before 0: floor, not towards 0
