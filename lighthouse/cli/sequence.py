"""``render --frames / --time / --turntable``: one scene's animation to a folder of images or one
video, in one warm session. The options are defined here and joined to ``render`` by one
decorator; the work is lighthouse/render/sequence.py's (imported when used: no numpy at start-up)."""

from __future__ import annotations

from pathlib import Path

import click

from lighthouse.cli.app import App
from lighthouse.cli.options import progress
from lighthouse.errors import SceneError

VIDEO_SUFFIXES = (".mp4", ".webm", ".gif")  # lighthouse/output/video.py's table (a test holds them equal)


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
                f"{', '.join(VIDEO_SUFFIXES)}.",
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
                type=click.IntRange(1, 100_000),  # lighthouse/render/sequence.MAX_FRAMES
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
    from lighthouse.output.targets import output_targets
    from lighthouse.render import Session
    from lighthouse.render import sequence as seq
    from lighthouse.scene.load import Frames
    from lighthouse.shards import parse_shard, select

    frames, at_time, turntable = options["frames"], options["at_time"], options["turntable"]
    option = "--frames" if frames is not None else "--time" if at_time is not None else "--turntable"
    if len(scenes) != 1:
        raise SceneError(f"{option} renders one scene, not {len(scenes)}")
    if (options["jobs"] or 1) > 1:
        raise SceneError(f"{option} renders in one session, whose programs every frame shares: drop --jobs")
    scene_path = Path(scenes[0])
    video = out is not None and Path(out).suffix.lower() in VIDEO_SUFFIXES
    if video and (at_time is not None or fmt is not None):
        raise SceneError(f"-o {out}: a video takes --frames or --turntable, without --format")
    part = parse_shard(options["shard"])
    if part is not None and (video or at_time is not None):
        raise SceneError(
            f"--shard {part.index}/{part.count}: a video or one frame is one file; --shard splits "
            "the frames written to a folder"
        )
    report = seq.Reporter(app.warn, lambda p: click.echo(str(p)), click.echo, progress)
    with Session(app.backend, search) as session:
        animation = Frames.read(scene_path, overrides)
        if at_time is not None:
            animation.need_time("--time")
            shots = [seq.Shot(animation.timeline.frame_of(at_time), lambda: animation.at(at_time))]
            targets = output_targets(out, [scene_path.stem], fmt)
        else:
            shots = (
                seq.frame_shots(animation, frames)
                if frames is not None
                else seq.turntable_shots(animation, turntable, session.resources)
            )
            if video:
                seq.render_video(session, shots, Path(out), seq.fps_of(animation), report, options["strict"])
                return
            names = [f"{scene_path.stem}.{s.number:04d}" for s in shots]
            targets = output_targets(_folder(out), names, fmt)
            if part is not None:  # an array task's frames: rank mod N of the frames' names
                chosen = select(names, part)
                if options["explain"]:
                    click.echo(part.describe(len(chosen), len(names)))
                shots, targets = [shots[i] for i in chosen], [targets[i] for i in chosen]
        seq.render_images(
            session, shots, targets, report, options["explain"], options["strict"], options["skip_existing"]
        )


def _folder(out: str | None) -> str:
    """-o as the folder a sequence of images goes to (a trailing slash: a folder even for one frame)."""
    from lighthouse.output.formats import format_of_suffix

    if out is None:
        return "./"
    if format_of_suffix(Path(out).suffix) and not Path(out).is_dir():
        raise SceneError(
            f"-o {out}: a sequence of images is written to a folder (-o {Path(out).with_suffix('')}/) "
            f"or a video ({', '.join(VIDEO_SUFFIXES)})"
        )
    return out if out.endswith(("/", "\\")) else out + "/"
