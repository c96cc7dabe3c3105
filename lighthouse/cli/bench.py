"""``lighthouse bench``: every method's cost against its error (CSV, JSON and a chart with the
Pareto front), the cel and outline timings, and (--detail-table) the table behind detail: auto."""

from __future__ import annotations

from pathlib import Path

import click

import lighthouse
from lighthouse.cli.app import App, pass_app
from lighthouse.cli.options import allow_read_option, flip_option, jobs_option, progress
from lighthouse.errors import SceneError
from lighthouse.shards import parse_shard


def _bar(items, label: str):
    with progress(items, label, show=lambda c: c.label() if hasattr(c, "label") else "") as bar:
        yield from bar


@click.command("bench")
@allow_read_option
@click.argument("scenes", nargs=-1, type=click.Path(path_type=Path, dir_okay=False))
@click.option(
    "-o",
    "--output",
    "out",
    type=click.Path(path_type=Path, file_okay=False),
    default=Path("bench/results"),
    help="Folder for bench.csv, bench.json and bench.png.",
)
@click.option("--quick", is_flag=True, help="A small subset of the built-in suite (a minute, not several).")
@click.option(
    "--frames",
    type=click.IntRange(min=1),
    default=7,
    show_default=True,
    help="Timed frames per configuration (median).",
)
@click.option(
    "--detail-table", is_flag=True, help="Measure the detail: auto table and write it into the package."
)
@flip_option("Each configuration")
@jobs_option("the built-in suite's configurations")
@click.option(
    "--shard",
    default=None,
    metavar="K/N",
    help="Measure the K-th (0-based) of N parts of the built-in suite (auto: this array task's; the "
    "extras in part 0) and write bench.part-K-of-N.json; lighthouse merge joins the parts.",
)
@pass_app
def command(
    app: App,
    scenes: tuple[Path, ...],
    out: Path,
    quick: bool,
    frames: int,
    detail_table: bool,
    flip: bool,
    jobs: int,
    shard: str | None,
) -> None:
    """Measure speed against accuracy: the built-in suite on analytic primitives, or SCENES' methods."""
    if out.suffix.lower() in (".csv", ".json", ".png") and not out.is_dir():
        raise SceneError(  # made as a folder, it would read as one of the files inside it
            f"-o {out}: bench writes bench.csv, bench.json and bench.png into a folder, not a file name "
            f"(e.g. -o {out.with_suffix('')}/)"
        )
    if detail_table:
        click.echo(str(lighthouse.detail_table(frames=frames, backend=app.backend, progress=_bar)))
        return
    part = parse_shard(shard)
    shard_ = None if part is None else (part.index, part.count)
    run = lighthouse.bench(
        scenes, quick=quick, frames=frames, jobs=jobs, shard=shard_, backend=app.backend, progress=_bar,
        flip=flip,
    )  # fmt: skip
    if part is not None:
        click.echo(str(run.write_part(out)))
        return
    publish_bench(run.rows, run.extras, run.machine, out)


def _measure_config(task) -> dict:
    """bench --jobs's work in a worker process (lighthouse.Bench.measure_in_worker), named here
    for the callers that hand it to worker processes themselves."""
    return lighthouse.Bench.measure_in_worker(task)


def write_bench_part(out: Path, part, quick: bool, meta: dict, rows: list, more: dict | None) -> Path:
    """A part of an array job's bench (``part`` a lighthouse.shards.Shard), for lighthouse merge."""
    return lighthouse.Bench(rows, more, meta, quick, (part.index, part.count)).write_part(out)


def publish_bench(rows: list, more: dict, meta: dict, out: Path) -> None:
    """The tables, the chart and the summary lines of a bench (of one run, or merged parts)."""
    run = lighthouse.Bench(rows, more, meta)
    for path in run.write(out):
        click.echo(str(path))
    for line in run.summary():
        click.echo(line, err=True)
