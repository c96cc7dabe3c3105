"""``render --frames / --time / --turntable``: one scene's animation to a folder of images or one
video, in one warm session. The options are defined here and joined to ``render`` by one
decorator; the work is lighthouse/jobs/sequence.py's (imported when used: no numpy at start-up).
Every option and the target are checked before the session starts: a refused run renders nothing."""

from __future__ import annotations

from pathlib import Path

import click

from lighthouse.cli.app import App
from lighthouse.cli.options import progress
from lighthouse.errors import SceneError
from lighthouse.output.video import SUFFIXES as VIDEO_SUFFIXES  # the writer's table (no numpy)


def sequence_options(command):
    """The three options, outermost last (click lists them in this order)."""
    for option in reversed(
        (
            click.option(
                "--frames",
                "frames",
                default=None,
                metavar="START:END[:STEP]",
                help="Render frames START to END (excluded, as a Python slice; either may be left out: "
                "0, the scene's last) at the scene's time.fps: into -o's folder as "
                "<stem>.<frame:04d>.<format>, or into one video where -o ends in "
                f"{', '.join(VIDEO_SUFFIXES)} (any other suffix is an error; a trailing slash, "
                "a folder).",
            ),
            click.option(
                "--time",
                "at_time",
                type=float,
                default=None,
                metavar="SECONDS",
                help="Render the one frame at SECONDS on the scene's clock (time:), to -o as a still.",
            ),
            click.option(
                "--turntable",
                type=click.IntRange(1, 100_000),  # lighthouse/jobs/sequence.MAX_FRAMES
                default=None,
                metavar="N",
                help="Render N frames of the camera orbiting the scene's centre (constant distance and "
                "elevation), into a folder or a video (-o turn.mp4); the scene needs no time:.",
            ),
        )
    ):
        command = option(command)
    return command


def asked(frames: str | None, at_time: float | None, turntable: int | None) -> bool:
    given = [
        n for n, v in (("--frames", frames), ("--time", at_time), ("--turntable", turntable)) if v is not None
    ]
    if len(given) > 1:
        raise SceneError(f"{' and '.join(given)}: give one of them")
    return bool(given)


def run(
    app: App,
    scenes,
    out: str | None,
    fmt: str | None,
    overrides,
    search,
    options: dict,
) -> None:
    """One scene's --frames, --time or --turntable (``options``: the render command's keywords)."""
    from lighthouse.frame import Session
    from lighthouse.jobs import sequence as seq
    from lighthouse.output.targets import output_targets, sequence_target
    from lighthouse.scene.load import Frames
    from lighthouse.shards import parse_shard, select

    frames, at_time, turntable = options["frames"], options["at_time"], options["turntable"]
    option = "--frames" if frames is not None else "--time" if at_time is not None else "--turntable"
    if len(scenes) != 1:
        raise SceneError(f"{option} renders one scene, not {len(scenes)}")
    if (options["jobs"] or 1) > 1:
        raise SceneError(f"{option} renders in one session, whose programs every frame shares: drop --jobs")
    scene_path = Path(scenes[0])
    # -o before the scene: a video's target is otherwise met only once its last frame is drawn.
    where = sequence_target(out) if at_time is None else None
    video = where.video if where is not None else None
    named_video = out is not None and Path(out).suffix.lower() in VIDEO_SUFFIXES
    if (at_time is not None and named_video) or (video is not None and fmt is not None):
        raise SceneError(f"-o {out}: a video takes --frames or --turntable, without --format")
    part = parse_shard(options["shard"])
    if part is not None and (where is None or video is not None):
        raise SceneError(
            f"--shard {part.index}/{part.count}: a video or one frame is one file; --shard splits "
            "the frames written to a folder"
        )
    animation = Frames.read(scene_path, overrides)
    if at_time is not None:
        shots = [seq.time_shot(animation, at_time)]
        targets = output_targets(out, [scene_path.stem], fmt)
    elif frames is not None:
        shots = seq.frame_shots(animation, frames)
    report = seq.Reporter(app.warn, lambda p: click.echo(str(p)), click.echo, progress)
    with Session(app.backend, search) as session:
        if turntable is not None:  # its centre is the resolved scene's, through the session's caches
            shots = seq.turntable_shots(animation, turntable, session.resources)
        if video is not None:
            seq.render_video(session, shots, video, seq.fps_of(animation), report, options["strict"])
            return
        if where is not None:
            names = [f"{scene_path.stem}.{s.number:04d}" for s in shots]
            targets = output_targets(where.folder, names, fmt)
            if part is not None:  # an array task's frames: rank mod N of the frames' names
                chosen = select(names, part)
                if options["explain"]:
                    click.echo(part.describe(len(chosen), len(names)))
                shots, targets = [shots[i] for i in chosen], [targets[i] for i in chosen]
        seq.render_images(
            session, shots, targets, report, options["explain"], options["strict"], options["skip_existing"]
        )
