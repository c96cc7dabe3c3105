"""``lighthouse render``: scenes to PNG or EXR files; the options turned into the arguments of
``lighthouse.render_files`` (lighthouse/batches.py), and what it reports printed."""

from __future__ import annotations

import os
import re
import time
from pathlib import Path

import click

from lighthouse.cli import sequence
from lighthouse.cli.app import App, pass_app
from lighthouse.cli.options import allow_read_option, glsl_option, progress, set_option
from lighthouse.cli.sequence import sequence_options
from lighthouse.errors import SceneError
from lighthouse.output.formats import NAMES
from lighthouse.shards import COUNT_VARIABLE, parse_shard, select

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


def default_jobs(scenes: int) -> int:
    """Worker processes when --jobs is not given: JOBS_DEFAULT (measured in make bench), for a
    batch long enough to repay starting them (each loads lighthouse and makes a context)."""
    return JOBS_DEFAULT if scenes >= JOBS_MIN_SCENES else 1


@click.command("render")
@allow_read_option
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
    "--dask",
    "dask",
    default=None,
    metavar="ADDRESS",
    envvar="LIGHTHOUSE_DASK",
    help="Render on the workers of a running Dask cluster: its scheduler's address (tcp://host:port) "
    "or scheduler file. The workers write the images, so they must see this folder at the same path "
    "(a shared filesystem). Needs the extra: pip install 'lighthouse[dask]'. Env: LIGHTHOUSE_DASK.",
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
    dask: str | None,
    skip_existing: bool,
    shard: str | None,
    verbose: bool,
    frames: str | None = None,
    at_time: float | None = None,
    turntable: int | None = None,
) -> None:
    """Render SCENES (YAML) to PNG or EXR; a failing scene is reported and the others still render."""
    from lighthouse.batches import output_paths, render_files

    overrides = list(sets) + ([f"render.size={parse_size(size)}"] if size else [])
    if sequence.asked(frames, at_time, turntable):  # an animation: lighthouse/cli/sequence.py
        from lighthouse.shaders import search_path

        if dask:  # a sequence is one scene's frames in one warm session
            raise SceneError(f"--dask {dask}: renders batches of scenes, not one scene's frames")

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
    if dask and jobs is not None:
        raise SceneError(f"--jobs {jobs} and --dask {dask}: the cluster's workers are the jobs (choose one)")
    jobs = min(jobs or default_jobs(len(scenes)), len(scenes))
    where = f" (Dask at {dask})" if dask else f" ({jobs} processes)" if jobs > 1 else ""
    start = time.perf_counter()
    with progress(scenes, f"rendering{where}") as bar:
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

        batch = render_files(
            scenes,
            set=overrides,
            glsl=glsl_dir,
            jobs=jobs,
            dask=dask,
            skip_existing=skip_existing,
            strict=strict,
            explain=explain,
            on_result=emit,
            backend=app.backend,
            raise_errors=app.traceback,
            targets=targets,
        )
    if verbose:
        took = f"{len(scenes)} scene(s) in {time.perf_counter() - start:.3f} s"
        if dask:
            click.echo(f"{took}; the Dask cluster at {dask}", err=True)
        elif jobs > 1:
            click.echo(f"{took}; {jobs} worker processes", err=True)
        else:
            s = batch.stats
            click.echo(
                f"{took}; 1 context ({batch.backend}); "
                f"{s['programs_compiled']} program(s) compiled, {s['program_hits']} reused",
                err=True,
            )
