"""``lighthouse merge``: the parts of an array job's comparison (``compare --shard K/N``) joined into
its sheet and table, as one ``compare`` would have made them (lighthouse/jobs/sweep_parts.py), or
a bench's parts into its tables (lighthouse/benchmark/parts.py). Each part is outside input, read
without trusting it: a bad one is one line naming the file and the field, exit 2."""

from __future__ import annotations

from pathlib import Path

import click

from lighthouse.cli.app import App, pass_app
from lighthouse.errors import SceneError
from lighthouse.output.formats import DEFAULT, NAMES, keeps_floats


@click.command("merge")
@click.argument("parts", nargs=-1, required=True, type=click.Path(path_type=Path, dir_okay=False))
@click.option(
    "-o",
    "--output",
    "out",
    type=click.Path(path_type=Path),
    required=True,
    help="The sheet (.png labelled, .exr the raw linear grid); for bench parts, their folder.",
)
@click.option("--format", "fmt", type=click.Choice(NAMES), default=None, help="Override the suffix's format.")
@click.option(
    "--json", "as_json", is_flag=True, help="Write the cell table beside the sheet, as compare --json."
)
@pass_app
def command(app: App, parts: tuple[Path, ...], out: Path, fmt: str | None, as_json: bool) -> None:
    """Join PARTS (compare --shard K/N's .npz files, or bench --shard K/N's .json files, every part
    once) into one sheet, or one bench's tables and chart."""
    from lighthouse.limits import shown_path  # numpy: not at the command line's start-up

    bench = [p.suffix.lower() == ".json" for p in parts]
    if any(bench) and not all(bench):
        odd = parts[bench.index(not bench[0])]
        raise SceneError(
            f"{shown_path(odd)}: a {'bench' if bench[0] else 'compare'} part was given first: merge joins "
            "the parts of one compare --shard (.npz) or of one bench --shard (.json), not both"
        )
    if bench[0]:
        from lighthouse.benchmark.parts import merge_bench
        from lighthouse.cli.bench import publish_bench

        if out.exists() and not out.is_dir():
            raise SceneError(f"-o {shown_path(out)}: bench parts merge into a folder, and this is a file")
        rows, more, meta = merge_bench(list(parts))
        out.mkdir(parents=True, exist_ok=True)
        publish_bench(rows, more, meta, out)
        return
    from lighthouse.cli.compare import publish
    from lighthouse.jobs.comparison import sweep_sheet
    from lighthouse.jobs.sweep_parts import merge
    from lighthouse.output.targets import check_replaceable, file_target

    sheet_path, chosen = file_target(out, fmt).final(DEFAULT)
    json_path = sheet_path.with_suffix(".json") if as_json else None
    if json_path is not None:
        check_replaceable(json_path)
    result, info, scene, reference = merge(list(parts), floats=keeps_floats(chosen))
    sheet, table = sweep_sheet(result, info, scene, reference)
    publish(app, sheet, table, sheet_path, chosen, json_path)
