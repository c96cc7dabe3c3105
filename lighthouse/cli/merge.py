"""``lighthouse merge``: the parts of an array job's comparison (``compare --shard K/N``) joined into
its sheet and table, as one ``compare`` would have made them (lighthouse/jobs/sweep_parts.py), or
a bench's parts into its tables (lighthouse/benchmark/parts.py). Each part is outside input, read
without trusting it: a bad one is one line naming the file and the field, exit 2."""

from __future__ import annotations

from pathlib import Path

import click

import lighthouse
from lighthouse.cli.app import App, pass_app
from lighthouse.cli.bench import publish_bench
from lighthouse.cli.sheets import publish
from lighthouse.output.formats import NAMES, keeps_floats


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
    if lighthouse.part_kind(parts) == "bench":
        run = lighthouse.merge_bench(parts, out)
        publish_bench(run.rows, run.extras, run.machine, out)
        return
    sheet_path, chosen, json_path = lighthouse.sheet_paths(out, fmt, table=as_json)
    publish(
        app, lighthouse.merge_sheet(parts, keep_floats=keeps_floats(chosen)), sheet_path, chosen, json_path
    )
