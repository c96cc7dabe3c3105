"""An animation's frames rendered in one warm session (programs compiled once): ``--frames``
(frame numbers at the scene's fps), ``--time`` (one frame), ``--turntable`` (the camera orbiting
the scene's centre), into a folder of images (``<stem>.<frame:04d>.<format>``) or one video.

Each frame's scene is built as --set would build it, from the scene file read once
(lighthouse/scene/load.Frames), so frame k is the still scene with the animated values given by
--set, byte for byte (tests/render/test_sequence.py)."""

from __future__ import annotations

import math
import re
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from lighthouse import maths
from lighthouse.errors import SceneError
from lighthouse.limits import FLOAT32_MAX, cut
from lighthouse.scene.load import Frames, SceneFile
from lighthouse.scene.resolve import resolve

MAX_FRAMES = 100_000  # a run's frames at most (--turntable's bound too): each is a pending job
MAX_FRAME_NUMBER = 2**31 - 1  # the shaders' u_frame is an int32 (lighthouse/frame/forward.py)
_DIGITS = 12  # digits of a number in --frames: past MAX_FRAME_NUMBER's 10, short of int()'s 4300


def parse_frames(text: str) -> tuple[int, int | None, int]:
    """'START:END[:STEP]' as a Python slice: END excluded, either end may be left out (0, the last)."""
    m = re.fullmatch(r"\s*(\d*)\s*:\s*(\d*)\s*(?::\s*(\d+)\s*)?", text)
    if not m:
        raise SceneError(
            f"--frames {cut(text)}: expected START:END or START:END:STEP (END excluded), e.g. 0:48"
        )
    if any(len(g.lstrip("0")) > _DIGITS for g in m.groups() if g):
        raise SceneError(f"--frames {cut(text)}: frame numbers are at most {MAX_FRAME_NUMBER}")
    start = int(m.group(1) or 0)
    end = int(m.group(2)) if m.group(2) else None
    step = int(m.group(3) or 1)
    if step < 1:
        raise SceneError(f"--frames {cut(text)}: STEP must be at least 1")
    if end is not None and end <= start:
        raise SceneError(
            f"--frames {cut(text)}: END ({end}) is excluded and must be greater than START ({start})"
        )
    return start, end, step


@dataclass(frozen=True)
class Shot:
    """One frame to render: its number (in file names) and how its scene is built."""

    number: int
    build: Callable[[], SceneFile]


def frame_shots(frames: Frames, text: str) -> list[Shot]:
    start, end, step = parse_frames(text)
    frames.need_time("--frames")
    if end is None:
        if frames.timeline.frames is None:
            raise frames.src.error(
                ("time",), f"--frames {cut(text)}: give END, or time.duration or time.frames", at_key=True
            )
        end = frames.timeline.frames
    numbers = range(start, end, step)
    if not numbers:
        raise SceneError(f"--frames {cut(text)}: no frames (the scene has {end}, from 0 to {end - 1})")
    if len(numbers) > MAX_FRAMES:
        raise SceneError(f"--frames {cut(text)}: {len(numbers)} frames, over the limit of {MAX_FRAMES} a run")
    if numbers[-1] > MAX_FRAME_NUMBER:
        raise SceneError(f"--frames {cut(text)}: frame numbers are at most {MAX_FRAME_NUMBER}")
    return [Shot(k, lambda k=k: frames.frame(k)) for k in numbers]


def time_shot(frames: Frames, seconds: float) -> Shot:
    """``--time SECONDS``: the one frame at that time on the scene's clock. The time must be a
    number the GPU can take (u_time is a float32) whose frame number fits u_frame (an int32);
    before 0 is allowed, as a key may be (the first key's value holds there)."""
    frames.need_time("--time")
    if not math.isfinite(seconds) or abs(seconds) > FLOAT32_MAX:
        raise SceneError(f"--time {seconds:g}: expected a finite number of seconds (within float32)")
    at = seconds * frames.timeline.fps  # the frame's number before rounding down (inf past 1e308)
    if not (math.isfinite(at) and -MAX_FRAME_NUMBER - 1 <= math.floor(at + 1e-9) <= MAX_FRAME_NUMBER):
        raise SceneError(
            f"--time {seconds:g}: its frame ({at:.0f} at {frames.timeline.fps:g} fps) is outside the "
            f"32-bit frame numbers ({-MAX_FRAME_NUMBER - 1} to {MAX_FRAME_NUMBER})"
        )
    return Shot(frames.timeline.frame_of(seconds), lambda: frames.at(seconds))


def turntable_shots(frames: Frames, count: int, resources) -> list[Shot]:
    """``count`` frames of the camera orbiting the scene's centre (framing's bounds centre) about
    its up axis: constant distance and elevation, the view turning with it; at time 0."""
    if count < 1:
        raise SceneError(f"--turntable {count}: give the number of frames (at least 1)")
    base = resolve(frames.at(0.0), resources)
    if base.view.camera.parent is not None:
        raise frames.src.error(("camera", "parent"), "--turntable orbits a camera that has no parent")
    from lighthouse.scene import framing

    centre = framing.bounds_centre(framing.world_points(base.nodes))
    axis = maths.normalize(base.view.up)
    eye, target = base.view.position - centre, base.view.target - centre

    def shot(k: int) -> Shot:
        turn = _rotation(axis, 2 * np.pi * k / count)
        extra = [
            (("camera", "position"), [float(v) for v in centre + turn @ eye], "--turntable"),
            (("camera", "target"), [float(v) for v in centre + turn @ target], "--turntable"),
        ]
        return Shot(k, lambda: frames.at(0.0, extra=extra))

    return [shot(k) for k in range(count)]


def _rotation(axis: np.ndarray, angle: float) -> np.ndarray:
    """Rodrigues' rotation by ``angle`` radians about the unit ``axis``."""
    k = np.array([[0, -axis[2], axis[1]], [axis[2], 0, -axis[0]], [-axis[1], axis[0], 0]])
    return np.eye(3) + np.sin(angle) * k + (1 - np.cos(angle)) * (k @ k)


def fps_of(frames: Frames) -> float:
    """The scene's fps; a scene without time: (a turntable) plays at 24."""
    return frames.timeline.fps if frames.timeline is not None else 24.0


@dataclass
class Reporter:
    """What the command prints: each warning once, each file written, an explanation; ``progress``
    (items, label) is the CLI's bar."""

    warn: Callable[[str], None]
    written: Callable[[Path], None]
    echo: Callable[[str], None]
    progress: Callable
    seen: set = field(default_factory=set)

    def warnings(self, lines) -> None:
        for w in lines:
            if w not in self.seen:
                self.seen.add(w)
                self.warn(w)


def render_images(
    session,
    shots: list[Shot],
    targets,
    report: Reporter,
    explain: bool,
    strict: bool,
    skip_existing: bool = False,
) -> None:
    """Each shot to its image target (lighthouse.output.targets.Target), written in the background
    while the next renders (lighthouse/output/writer.py), in order; ``explain`` for the first;
    ``skip_existing``: a frame whose file holds its hash is kept (a sequence resumed)."""
    from lighthouse.jobs.batch import as_error, prepare_scene
    from lighthouse.output.writer import ImageWriter

    writer = ImageWriter()

    def take(done) -> None:
        for d in done:
            if d.error is not None:
                raise as_error(d.error, d.key)
            report.written(d.value)

    try:
        with report.progress(list(zip(shots, targets, strict=True)), "rendering frames") as bar:
            for shot, target in bar:
                scene = resolve(shot.build(), session.resources)
                first = shot is shots[0]
                prepared = prepare_scene(session, scene, target, explain and first, strict, skip_existing)
                report.warnings(prepared.warnings)
                if prepared.explained:
                    report.echo("\n".join(prepared.explained))
                writer.submit(scene.file.path, prepared.write)
                take(writer.finished())
        take(writer.finished(wait=True))
    finally:
        writer.close(cancel=True)


def render_video(session, shots: list[Shot], path: Path, fps: float, report: Reporter, strict: bool) -> None:
    """Each shot's 8-bit pixels (the PNG's encoding, alpha dropped) into the video ``path``, whose
    place lighthouse.output.targets.sequence_target checked before; a write that fails all the
    same (a full disk) is one line, as an image's is."""
    from lighthouse.errors import RenderError, written_error
    from lighthouse.output.video import check_size, video_kind, write_video

    first = resolve(shots[0].build(), session.resources)
    size = tuple(first.render.size)
    check_size(video_kind(path), size, first.file.source, ("render", "size"))

    def pixels():
        with report.progress(shots, "rendering frames") as bar:
            for shot in bar:
                scene = first if shot is shots[0] else resolve(shot.build(), session.resources)
                drawn = session.draw(scene, encode=(scene.render.encoding, False))
                empty = session.nothing_visible(scene)
                if empty and strict:
                    raise RenderError(empty)
                report.warnings(list(scene.warnings) + ([empty] if empty else []))
                if not drawn.finite:
                    raise RenderError(f"{path}: frame {shot.number} has pixels that are not finite")
                yield drawn.pixels

    try:
        write_video(path, fps, size, pixels())
    except OSError as exc:
        raise RenderError(f"{path}: cannot write the video: {written_error(exc)}") from None
    report.written(path)
