"""``lighthouse render``: scenes to PNG or EXR files; the options turned into the arguments of
``lighthouse.render_files`` (lighthouse/batches.py), and what it reports printed."""

from __future__ import annotations

import time
from pathlib import Path

import click

import lighthouse
from lighthouse.cli import sequence
from lighthouse.cli.app import App, pass_app
from lighthouse.cli.options import allow_read_option, progress, size_sets
from lighthouse.cli.render_options import default_jobs, render_options
from lighthouse.cli.sequence import sequence_options
from lighthouse.errors import SceneError
from lighthouse.shards import parse_shard, select


@click.command("render")
@allow_read_option
@click.argument("scenes", nargs=-1, required=True, type=click.Path(path_type=Path, dir_okay=False))
@render_options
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
    overrides = list(sets) + size_sets(size)
    if sequence.asked(frames, at_time, turntable):  # an animation: lighthouse/cli/sequence.py
        if dask:  # a sequence is one scene's frames in one warm session
            raise SceneError(f"--dask {dask}: renders batches of scenes, not one scene's frames")
        asked = dict(frames=frames, at_time=at_time, turntable=turntable, jobs=jobs, shard=shard)
        asked.update(explain=explain, strict=strict, skip_existing=skip_existing)
        return sequence.run(app, scenes, out, fmt, overrides, glsl_dir, asked)
    targets = lighthouse.output_paths(
        list(scenes), out, fmt, overrides
    )  # the whole batch's, parts never collide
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

        batch = lighthouse.render_files(
            scenes, set=overrides, glsl=glsl_dir, jobs=jobs, dask=dask, skip_existing=skip_existing,
            strict=strict, explain=explain, on_result=emit, backend=app.backend, raise_errors=app.traceback,
            targets=targets,
        )  # fmt: skip
    if verbose:
        took, s = f"{len(scenes)} scene(s) in {time.perf_counter() - start:.3f} s", batch.stats
        if dask:
            took += f"; the Dask cluster at {dask}"
        elif jobs > 1:
            took += f"; {jobs} worker processes"
        else:
            took += f"; 1 context ({batch.backend}); {s['programs_compiled']} program(s) compiled, "
            took += f"{s['program_hits']} reused"
        click.echo(took, err=True)
