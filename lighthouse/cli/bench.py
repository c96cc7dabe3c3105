"""``lighthouse bench``: every method's cost against its error (CSV, JSON and a chart with the
Pareto front), the cel and outline timings, and (--detail-table) the table behind detail: auto."""

from __future__ import annotations

from pathlib import Path

import click

from lighthouse.cli.app import App, pass_app
from lighthouse.cli.options import allow_read_option, jobs_option, progress
from lighthouse.errors import SceneError


def _measure_config(task) -> dict:
    """One configuration of the built-in suite measured in a worker process (bench --jobs)."""
    from lighthouse.benchmark.measure import Measurer
    from lighthouse.jobs.batch import worker_session

    _, config, frames, _ = task
    measurer = Measurer(worker_session(), frames)
    m = measurer.measure_text(config.scene_text(), f"{config.model}/{config.light}/{config.size}")
    return {**config.as_dict(), **vars(m)}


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
    jobs: int,
    shard: str | None,
) -> None:
    """Measure speed against accuracy: the built-in suite on analytic primitives, or SCENES' methods."""
    from lighthouse.benchmark import extras, report
    from lighthouse.benchmark.measure import Measurer
    from lighthouse.benchmark.suite import builtin_suite
    from lighthouse.benchmark.user_scenes import scene_rows
    from lighthouse.frame import Session

    if out.suffix.lower() in (".csv", ".json", ".png") and not out.is_dir():
        raise SceneError(  # made as a folder, it would read as one of the files inside it
            f"-o {out}: bench writes bench.csv, bench.json and bench.png into a folder, not a file name "
            f"(e.g. -o {out.with_suffix('')}/)"
        )
    from lighthouse.shards import parse_shard

    part = parse_shard(shard) if not detail_table else None
    if part is not None and scenes:
        raise SceneError("--shard splits the built-in suite's configurations, not SCENES")
    configs = builtin_suite(quick)
    ranks = [r for r in range(len(configs)) if part is None or r % part.count == part.index]
    with Session(app.backend) as session:
        meta = report.machine(session.frame.gpu.info())
        measurer = Measurer(session, frames)
        if detail_table:
            from lighthouse.benchmark import detail_table as dt

            table = dt.generate(measurer, lambda jobs: _bar(jobs, "detail table"))
            click.echo(dt.write(table, meta))
            return
        if scenes:
            rows = scene_rows(session, measurer, list(scenes), lambda c: _bar(c, "configurations"))
        elif jobs > 1:
            from lighthouse.jobs.batch import in_workers

            mine = [configs[r] for r in ranks]
            shown = iter(_bar(mine, f"configurations ({jobs} processes)"))
            rows = []

            def emit(row) -> None:
                next(shown, None)
                rows.append(row)

            in_workers(jobs, _measure_config, [(c, frames) for c in mine], app.backend, None, emit)
        else:
            rows = []
            for config in _bar([configs[r] for r in ranks], "configurations"):
                m = measurer.measure_text(config.scene_text(), f"{config.model}/{config.light}/{config.size}")
                rows.append({**config.as_dict(), **vars(m)})
        if part is not None:
            for rank, row in zip(ranks, rows, strict=True):
                row["rank"] = rank  # the suite's order, for the merge
            if part.index != 0:  # the extras are measured once, in part 0
                click.echo(str(write_bench_part(out, part, quick, meta, rows, None)))
                return
        more = {
            "cel": extras.cel_methods(measurer, 256 if quick else 512),
            "outlines": extras.outline_methods(measurer, 256 if quick else 512),
            "lights": extras.light_counts(measurer, *((256, (1, 16, 256)) if quick else ())),
        }
        if not quick:
            more["auto"] = extras.auto_detail(measurer)
    if part is not None:
        click.echo(str(write_bench_part(out, part, quick, meta, rows, more)))
        return
    publish_bench(rows, more, meta, out)


def write_bench_part(out: Path, part, quick: bool, meta: dict, rows: list, more: dict | None) -> Path:
    """A part of an array job's bench: its rows (and part 0's extras), for lighthouse merge."""
    import json

    from lighthouse import __version__
    from lighthouse.benchmark.parts import KIND
    from lighthouse.output.atomic import atomic_path

    path = out / f"bench.part-{part.index}-of-{part.count}.json"
    document = {
        "kind": KIND, "version": __version__, "shard": [part.index, part.count], "quick": quick,
        "meta": meta, "rows": rows, "extras": more,
    }  # fmt: skip
    with atomic_path(path) as tmp:
        tmp.write_text(json.dumps(document, default=float) + "\n")
    return path


def publish_bench(rows: list, more: dict, meta: dict, out: Path) -> None:
    """The tables, the chart and the summary lines of a bench (of one run, or merged parts)."""
    from lighthouse.benchmark import extras, report

    for path in report.write_tables(rows, more, meta, out):
        click.echo(str(path))
    if any(r.get("rmse_steps") is not None for r in rows):
        click.echo(str(report.chart(rows, meta, out / "bench.png")))
    cel, outl = more["cel"]["draw_ms"], more["outlines"]["draw_ms"]
    click.echo("cel: " + ", ".join(f"{k} {v:.2f} ms" for k, v in cel.items()), err=True)
    click.echo("outlines: " + ", ".join(f"{k} {v:.2f} ms" for k, v in outl.items()), err=True)
    click.echo(extras.light_counts_line(more["lights"]), err=True)
    for name, a in more.get("auto", {}).items():
        click.echo(
            f"detail auto, {name}: {a['speedup']:.1f}x faster than detail {extras.FIXED_HIGH} "
            f"({a['auto_triangles']} vs {a['fixed_triangles']} triangles), RMSE {a['auto_rmse_steps']:.2f} "
            f"vs {a['fixed_rmse_steps']:.2f} steps",
            err=True,
        )
