"""``render --frames / --time / --turntable``: one scene's animation to a folder of images or one
video, in one warm session. The options are defined here and joined to ``render`` by one
decorator; the work is lighthouse.render_sequence's (imported when used: no numpy at start-up).
Every option and the target are checked before the session starts: a refused run renders nothing."""

from __future__ import annotations

import click

import lighthouse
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


def run(app: App, scenes, out: str | None, fmt: str | None, overrides, glsl, options: dict) -> None:
    """One scene's --frames, --time or --turntable (``options``: the render command's keywords)."""
    frames, at_time, turntable = options["frames"], options["at_time"], options["turntable"]
    option = "--frames" if frames is not None else "--time" if at_time is not None else "--turntable"
    if len(scenes) != 1:
        raise SceneError(f"{option} renders one scene, not {len(scenes)}")
    if (options["jobs"] or 1) > 1:
        raise SceneError(f"{option} renders in one session, whose programs every frame shares: drop --jobs")
    lighthouse.render_sequence(
        scenes[0], out, frames=frames, time=at_time, turntable=turntable, format=fmt, set=overrides,
        glsl=glsl, shard=options["shard"], explain=options["explain"], strict=options["strict"],
        skip_existing=options["skip_existing"], backend=app.backend, on_written=lambda p: click.echo(str(p)),
        on_warning=app.warn, on_explain=click.echo, progress=progress,
    )  # fmt: skip
