"""``lighthouse render``: scenes to PNG or EXR files, all in one process, context and program cache."""

from __future__ import annotations

import os
import re
import time
from collections import Counter
from pathlib import Path

import click

from lighthouse.cli import sequence
from lighthouse.cli.app import App, pass_app
from lighthouse.cli.options import glsl_option, progress, set_option
from lighthouse.cli.sequence import sequence_options
from lighthouse.errors import LighthouseError, SceneError, internal_error
from lighthouse.output.formats import NAMES
from lighthouse.output.targets import Target, output_targets
from lighthouse.shards import COUNT_VARIABLE, parse_shard, select
from lighthouse.signals import held

# --jobs when not given: 2 processes (where there are 2 cores) for batches of 8 scenes or more.
# Measured here (make bench, 100 scenes of 512x512): 2 took 0.88x the time of 1; each process
# starts lighthouse and a context (about 0.4 s), which a shorter batch does not repay.
JOBS_DEFAULT = min(2, os.cpu_count() or 1)
JOBS_MIN_SCENES = 8


def parse_size(text: str | None) -> str | None:
    """'640x480' -> the --set value '[640, 480]'."""
    if text is None:
        return None
    m = re.fullmatch(r"\s*(\d+)\s*[xX]\s*(\d+)\s*", text)
    if not m:
        raise SceneError(f"--size {text}: expected WIDTHxHEIGHT, e.g. 512x512")
    return f"[{m.group(1)}, {m.group(2)}]"


def output_paths(
    scenes: list[Path], text: str | None, fmt: str | None, overrides=()
) -> list[tuple[Target, str | None]]:
    """Where each scene is written (lighthouse.output.targets), and its format where it is decided
    before rendering. ``text`` is -o as typed. Two scenes that would write the same file are an
    error here, before anything renders: in a folder only scenes of one stem can collide, so only
    those are loaded now, for their render.format, which then holds for their render."""
    targets = output_targets(text, [s.stem for s in scenes], fmt)
    stems = Counter(t.path for t in targets)
    targets = [
        t.decided(_scene_format(s, overrides)) if t.fmt is None and stems[t.path] > 1 else t
        for s, t in zip(scenes, targets, strict=True)
    ]
    writers: dict[Path, tuple[Path, list[Path]]] = {}  # resolved -> (as shown, scenes)
    for s, t in zip(scenes, targets, strict=True):
        if t.fmt is not None:  # undecided: a stem of its own, or a scene that fails to load
            path = t.final_path(t.fmt)  # whether a file can go there is each write's to say
            writers.setdefault(path.resolve(), (path, []))[1].append(s)
    clashes = [
        f"{', '.join(map(str, group[:-1]))} and {group[-1]} would {'both' if len(group) == 2 else 'all'} "
        f"write {path}"
        for path, group in writers.values()
        if len(group) > 1
    ]
    if clashes:
        raise SceneError(
            f"{'; '.join(clashes)}: nothing was rendered (rename one, or render them to separate folders)"
        )
    return [(t, t.fmt) for t in targets]


def default_jobs(scenes: int) -> int:
    """Worker processes when --jobs is not given: JOBS_DEFAULT (measured in make bench), for a
    batch long enough to repay starting them (each loads lighthouse and makes a context)."""
    return JOBS_DEFAULT if scenes >= JOBS_MIN_SCENES else 1


def _render_in_workers(app, jobs, scenes, targets, overrides, explain, strict, search, skip_existing) -> None:
    from lighthouse.render.batch import run_in_workers

    tasks = [
        (s, t, overrides, explain, strict, skip_existing) for s, (t, _) in zip(scenes, targets, strict=True)
    ]
    with progress(tasks, f"rendering ({jobs} processes)") as bar:
        counted = iter(bar)

        def emit(outcome) -> None:
            next(counted, None)
            for w in outcome.warnings:
                app.warn(w)
            if outcome.explained:
                click.echo("\n".join(outcome.explained))
            if outcome.error is None:
                click.echo(outcome.path)
                return
            click.echo(outcome.error if outcome.internal else f"error: {outcome.error}", err=True)
            app.fail(outcome.exit_code)

        run_in_workers(jobs, tasks, app.backend, search, emit, app.traceback)


def _scene_format(path: Path, overrides) -> str | None:
    """The scene's render.format (after --set), or None when it does not load: the render loop
    loads it again and reports why, as for any scene."""
    from lighthouse.scene import load_scene

    try:
        return load_scene(path, overrides).scene.render.format
    except Exception:  # whatever it is, it is that scene's failure, reported in its turn
        return None


@click.command("render")
@click.argument("scenes", nargs=-1, required=True, type=click.Path(path_type=Path, dir_okay=False))
@click.option(
    "-o",
    "--output",
    "out",
    type=click.Path(),  # a str: a Path would drop the trailing slash that asks for a folder
    default=None,
    help="Output file for one scene (a .png or .exr suffix names the format; none: the format's is "
    "added), or folder for several (each <scene stem>.<format>; two scenes may not write one file). "
    "Default: .",
)
@click.option("--size", default=None, metavar="WxH", help="Override render.size, e.g. 1024x768.")
@click.option(
    "--format",
    "fmt",
    type=click.Choice(NAMES),
    default=None,
    help="Override render.format (default: the -o suffix, else the scene's).",
)
@set_option
@glsl_option
@click.option(
    "--explain",
    is_flag=True,
    help="Print each object's tessellation (and detail: auto's choice), the "
    "programs and passes, and what was not compiled.",
)
@click.option(
    "--strict",
    is_flag=True,
    help="Fail a scene (exit 1, nothing written) whose image shows nothing, instead of warning.",
)
@click.option(
    "-j",
    "--jobs",
    type=click.IntRange(1, 256),
    default=None,
    help="Worker processes, each with its own context, sharing the batch (default: "
    f"{JOBS_DEFAULT} for {JOBS_MIN_SCENES} scenes or more, else 1); the images are those of --jobs 1.",
)
@click.option(
    "--skip-existing",
    is_flag=True,
    help="Keep an output that already holds this scene's hash (its settings, GLSL, the files it "
    "read and the version): a batch resumed after a crash or a preempted array task renders only "
    "what is missing or changed.",
)
@click.option(
    "--shard",
    default=None,
    metavar="K/N",
    help="Render the K-th (0-based) of N disjoint parts of the batch (by scene path); auto/N or auto: "
    "the part of this Slurm array task or Kubernetes indexed job (a Slurm array task picks its own "
    f"part without the option). Env for Kubernetes' count: {COUNT_VARIABLE}.",
)
@click.option(
    "-v", "--verbose", is_flag=True, help="Report the context, program cache and timings on stderr."
)
@sequence_options
@pass_app
def command(
    app: App,
    scenes: tuple[Path, ...],
    out: str | None,
    size: str | None,
    fmt: str | None,
    sets: tuple[str, ...],
    glsl_dir: Path | None,
    explain: bool,
    strict: bool,
    jobs: int | None,
    skip_existing: bool,
    shard: str | None,
    verbose: bool,
    frames: str | None = None,
    at_time: float | None = None,
    turntable: int | None = None,
) -> None:
    """Render SCENES (YAML) to PNG or EXR; a failing scene is reported and the others still render."""
    from lighthouse.output.writer import ImageWriter
    from lighthouse.render import Session
    from lighthouse.render.batch import as_error, prepare
    from lighthouse.shaders import search_path

    overrides = list(sets) + ([f"render.size={parse_size(size)}"] if size else [])
    if sequence.asked(frames, at_time, turntable):  # an animation: lighthouse/cli/sequence.py
        search = search_path(glsl_dir) if glsl_dir else None
        asked = dict(frames=frames, at_time=at_time, turntable=turntable, jobs=jobs, shard=shard)
        asked.update(explain=explain, strict=strict, skip_existing=skip_existing)
        return sequence.run(app, scenes, out, fmt, overrides, search, asked)
    targets = output_paths(list(scenes), out, fmt, overrides)  # the whole batch's: parts never collide
    part = parse_shard(shard)
    if part is not None:
        chosen = select([str(s) for s in scenes], part)
        if explain:
            click.echo(part.describe(len(chosen), len(scenes)))
        scenes, targets = tuple(scenes[i] for i in chosen), [targets[i] for i in chosen]
        if not scenes:
            return
    search = search_path(glsl_dir) if glsl_dir else None
    start = time.perf_counter()
    jobs = min(jobs or default_jobs(len(scenes)), len(scenes))
    if jobs > 1:
        _render_in_workers(app, jobs, scenes, targets, overrides, explain, strict, search, skip_existing)
        if verbose:
            click.echo(
                f"{len(scenes)} scene(s) in {time.perf_counter() - start:.3f} s; {jobs} worker processes",
                err=True,
            )
        return

    def failed(exc: BaseException, scene_path: Path) -> None:
        """One scene's failure, reported as the error boundary does; the batch goes on."""
        exc = as_error(exc, scene_path)
        if app.traceback:
            raise exc
        if isinstance(exc, LighthouseError):
            app.error(str(exc))
            app.fail(exc.exit_code)
        else:  # a bug: this scene's, reported as such
            click.echo(internal_error(exc, scene_path), err=True)
            app.fail(1)

    def report(take) -> None:
        """The writes ``take()`` hands back, in the batch's order: each image's line on stdout (or
        its error). Held, so that a signal never falls between an image taken back and its line."""
        with held():
            for d in take():
                if d.error is not None:
                    failed(d.error, d.key)
                else:
                    click.echo(str(d.value))

    # Each image is compressed and written in a background thread while the next renders, a
    # bounded few waiting (lighthouse/output/writer.py); lines and errors come back in order.
    writer = ImageWriter()
    with Session(app.backend, search) as session:
        items = list(zip(scenes, targets, strict=True))
        try:
            with progress(items, "rendering") as bar:
                for scene_path, (target, _) in bar:
                    try:
                        prepared = prepare(
                            session, scene_path, target, overrides, explain, strict, skip_existing
                        )
                        for w in prepared.warnings:
                            app.warn(w)
                        if prepared.explained:
                            click.echo("\n".join(prepared.explained))
                        writer.submit(scene_path, prepared.write)
                    except Exception as exc:
                        failed(exc, scene_path)
                    report(writer.finished)
                report(lambda: writer.finished(wait=True))
        finally:
            report(lambda: writer.close(cancel=True))  # on an exception: the write under way finishes
        if verbose:
            s = session.stats
            backend = session.backend_name
            click.echo(
                f"{len(scenes)} scene(s) in {time.perf_counter() - start:.3f} s; 1 context ({backend}); "
                f"{s['programs_compiled']} program(s) compiled, {s['program_hits']} reused",
                err=True,
            )
