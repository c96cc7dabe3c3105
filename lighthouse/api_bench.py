"""Speed against accuracy, from Python: ``lighthouse.bench`` measures the built-in suite (or scene
files' methods) and the extras (cel, outlines, light counts, detail: auto) into a ``Bench``.

    import lighthouse
    run = lighthouse.bench(quick=True, frames=3)
    run.write("bench/results")   # bench.csv, bench.json, bench.png
    run.summary()                # the lines ``lighthouse bench`` prints on stderr

``lighthouse bench`` and ``lighthouse merge`` (of bench parts) are these calls and their printing.
"""

from __future__ import annotations

import json
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path

from lighthouse import api_arguments as args
from lighthouse.errors import ArgumentError, SceneError


@dataclass
class Bench:
    """One bench's results: ``rows`` (a configuration each: its settings, draw time and error),
    ``extras`` (cel, outlines, lights and, unless quick, auto; None in a part other than 0),
    ``machine`` (the context and host it ran on), ``quick``, and ``shard`` (K, N) for one part of
    an array job's run (None: the whole suite)."""

    rows: list[dict]
    extras: dict | None
    machine: dict
    quick: bool = False
    shard: tuple[int, int] | None = None

    def write(self, folder: str | Path) -> list[Path]:
        """bench.csv, bench.json and (where the rows have errors) the chart bench.png in ``folder``."""
        from lighthouse.benchmark import report

        folder = Path(folder)
        paths = report.write_tables(self.rows, self.extras, self.machine, folder)
        if any(r.get("rmse_steps") is not None for r in self.rows):
            paths.append(report.chart(self.rows, self.machine, folder / "bench.png"))
        if any(r.get("flip") is not None for r in self.rows):
            paths.append(report.chart(self.rows, self.machine, folder / "bench_flip.png", y="flip"))
        return paths

    def write_part(self, folder: str | Path) -> Path:
        """A part of an array job's run as bench.part-K-of-N.json in ``folder``, for ``merge_bench``."""
        from lighthouse import __version__
        from lighthouse.benchmark.parts import KIND
        from lighthouse.output.atomic import atomic_path

        if self.shard is None:
            raise ArgumentError("shard", "a part's (K, N) (this Bench is a whole run)")
        index, count = self.shard
        path = Path(folder) / f"bench.part-{index}-of-{count}.json"
        document = {
            "kind": KIND, "version": __version__, "shard": [index, count], "quick": self.quick,
            "meta": self.machine, "rows": self.rows, "extras": self.extras,
        }  # fmt: skip
        with atomic_path(path) as tmp:
            tmp.write_text(json.dumps(document, default=float) + "\n")
        return path

    def summary(self) -> list[str]:
        """The extras in a few lines: the cel and outline times, the light counts, detail: auto."""
        from lighthouse.benchmark import extras

        more = self.extras or {}
        cel, outl = more["cel"]["draw_ms"], more["outlines"]["draw_ms"]
        lines = [
            "cel: " + ", ".join(f"{k} {v:.2f} ms" for k, v in cel.items()),
            "outlines: " + ", ".join(f"{k} {v:.2f} ms" for k, v in outl.items()),
            extras.light_counts_line(more["lights"]),
        ]
        for name, a in more.get("auto", {}).items():
            lines.append(
                f"detail auto, {name}: {a['speedup']:.1f}x faster than detail {extras.FIXED_HIGH} "
                f"({a['auto_triangles']} vs {a['fixed_triangles']} triangles), "
                f"RMSE {a['auto_rmse_steps']:.2f} vs {a['fixed_rmse_steps']:.2f} steps"
            )
        return lines

    @staticmethod
    def measure_in_worker(task) -> dict:
        """One configuration of the built-in suite measured in a worker process's session (the work
        bench hands each of its ``jobs``): ``task`` is (index, config, frames, flip, traceback)."""
        from lighthouse.benchmark.measure import Measurer
        from lighthouse.jobs.batch import worker_session

        _, config, frames, flip, _ = task
        return _row(Measurer(worker_session(), frames, flip), config)


def _row(measurer, config) -> dict:
    m = measurer.measure_text(config.scene_text(), f"{config.model}/{config.light}/{config.size}")
    return {**config.as_dict(), **vars(m)}


def bench(
    scenes: Sequence[str | Path] = (),
    *,
    quick: bool = False,
    frames: int = 7,
    jobs: int = 1,
    shard: tuple[int, int] | None = None,
    backend: str | None = None,
    progress: Callable | None = None,
    flip: bool = False,
) -> Bench:
    """Measure the built-in suite on analytic primitives (``quick``: a small subset), or each method
    of ``scenes``, ``frames`` timed frames a configuration (their median), and the extras;
    ``flip``: each row's NVIDIA FLIP beside its RMSE (the optional flip-evaluator package).
    ``jobs`` > 1: the suite's configurations in that many worker processes (the times then shared
    cores'); ``shard`` (K, N): only part K of the suite (the extras in part 0), for ``write_part``;
    ``progress(items, label)`` wraps each loop (a progress bar)."""
    from lighthouse.benchmark import extras, report
    from lighthouse.benchmark.measure import Measurer
    from lighthouse.benchmark.suite import builtin_suite
    from lighthouse.benchmark.user_scenes import scene_rows
    from lighthouse.frame import Renderer

    scenes = [Path(s) for s in args.items_of("scenes", scenes, "a list of scene files")]
    frames = args.whole("frames", frames, "a number of timed frames", 1, 10**6)
    jobs = args.whole("jobs", jobs, "a number of worker processes", 1, 256)
    args.backend(backend)
    flip = args.flag("flip", flip)
    if flip:  # before anything runs: a plain install has no FLIP
        from lighthouse.metrics import require_flip

        require_flip()
    bar = progress or (lambda items, label: items)
    if shard is not None and scenes:
        raise SceneError("--shard splits the built-in suite's configurations, not SCENES")
    configs = builtin_suite(args.flag("quick", quick))
    ranks = [r for r in range(len(configs)) if shard is None or r % shard[1] == shard[0]]
    with Renderer(backend) as session:
        meta = report.machine(session.frame.gpu.info())
        measurer = Measurer(session, frames, flip)
        if scenes:
            rows = scene_rows(session, measurer, scenes, lambda c: bar(c, "configurations"))
        elif jobs > 1:
            from lighthouse.jobs.batch import in_workers

            mine = [configs[r] for r in ranks]
            shown = iter(bar(mine, f"configurations ({jobs} processes)"))
            rows = []

            def emit(row) -> None:
                next(shown, None)
                rows.append(row)

            tasks = [(c, frames, flip) for c in mine]
            in_workers(jobs, Bench.measure_in_worker, tasks, backend, None, emit)
        else:
            rows = [_row(measurer, c) for c in bar([configs[r] for r in ranks], "configurations")]
        if shard is not None:
            for rank, row in zip(ranks, rows, strict=True):
                row["rank"] = rank  # the suite's order, for the merge
            if shard[0] != 0:  # the extras are measured once, in part 0
                return Bench(rows, None, meta, quick, tuple(shard))
        more = {
            "cel": extras.cel_methods(measurer, 256 if quick else 512),
            "outlines": extras.outline_methods(measurer, 256 if quick else 512),
            "lights": extras.light_counts(measurer, *((256, (1, 16, 256)) if quick else ())),
        }
        if not quick:
            more["auto"] = extras.auto_detail(measurer)
    return Bench(rows, more, meta, quick, None if shard is None else tuple(shard))


def detail_table(*, frames: int = 7, backend: str | None = None, progress: Callable | None = None) -> Path:
    """Measure the table behind detail: auto (``frames`` timed frames an entry) and write it into
    the package; returns its path."""
    from lighthouse.benchmark import detail_table as dt
    from lighthouse.benchmark import report
    from lighthouse.benchmark.measure import Measurer
    from lighthouse.frame import Renderer

    frames = args.whole("frames", frames, "a number of timed frames", 1, 10**6)
    args.backend(backend)
    bar = progress or (lambda items, label: items)
    with Renderer(backend) as session:
        meta = report.machine(session.frame.gpu.info())
        table = dt.generate(Measurer(session, frames), lambda jobs: bar(jobs, "detail table"))
        return Path(dt.write(table, meta))


def merge_bench(parts: Sequence[str | Path], folder: str | Path) -> Bench:
    """The parts of one bench --shard run (every part once) joined into one run's results, in the
    suite's order, to be written into ``folder`` (made here; an error where it is a file)."""
    from lighthouse.api_sheets import part_kind
    from lighthouse.benchmark.parts import merge_bench as merged
    from lighthouse.limits import shown_path

    part_kind(parts)
    out = Path(folder)
    if out.exists() and not out.is_dir():
        raise SceneError(f"-o {shown_path(out)}: bench parts merge into a folder, and this is a file")
    rows, more, meta = merged([Path(p) for p in parts])
    out.mkdir(parents=True, exist_ok=True)
    return Bench(rows, more, meta)
