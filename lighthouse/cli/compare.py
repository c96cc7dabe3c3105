"""``lighthouse compare``: one scene across settings (or image files) laid out in a labelled sheet,
with the exact reference, errors, times and difference heat maps."""

from __future__ import annotations

from pathlib import Path

import click

import lighthouse
from lighthouse.cli.app import App, pass_app
from lighthouse.cli.options import allow_read_option, flip_option, jobs_option, set_option
from lighthouse.cli.sheets import compared, publish, scene_part, scene_sheet
from lighthouse.errors import SceneError
from lighthouse.output.formats import NAMES, format_of_suffix, keeps_floats
from lighthouse.shards import parse_shard

__all__ = ["command", "scene_sheet"]  # scene_sheet: the tests make sheets through it


@click.command("compare")
@allow_read_option
@click.argument("inputs", nargs=-1, required=True, type=click.Path(path_type=Path, dir_okay=False))
@click.option(
    "--vary",
    "varies",
    multiple=True,
    metavar="KEY.PATH=V1,V2,...",
    help="A scene key and its values: one gives a row, two a grid (first down, second across), "
    "more a grid per value of the rest.",
)
@click.option(
    "--reference",
    type=click.Choice(["analytic"]),
    default=None,
    help="Add the exact NumPy reference as a column, and each cell's error against it.",
)
@click.option(
    "--diff", is_flag=True, help="Add a heat map of each cell's difference to the reference or baseline."
)
@flip_option("With --reference: each cell")
@click.option(
    "--baseline",
    default=None,
    metavar="KEY=VALUE|FILE",
    help="Diff against this cell (a varied key's value) or, for image files, this file.",
)
@click.option(
    "-o",
    "--output",
    "out",
    type=click.Path(path_type=Path, dir_okay=False),
    default=None,
    help="The sheet (default <scene stem>_sheet.png, or <first image>_compare.png).",
)
@click.option(
    "--format",
    "fmt",
    type=click.Choice(NAMES),
    default=None,
    help="png (labelled; default) or exr (the raw linear grid, no text).",
)
@click.option(
    "--json", "as_json", is_flag=True, help="Write the cell table (settings, error, time) beside the sheet."
)
@click.option("--size", default=None, metavar="WxH", help="Override render.size of every cell.")
@jobs_option("the cells (their rendering and references)")
@click.option(
    "--shard",
    default=None,
    metavar="K/N",
    help="Render the K-th (0-based) of N parts of the cells (auto: this array task's) and write them "
    "as <sheet stem>.part-K-of-N.npz; lighthouse merge joins the parts into the sheet.",
)
@set_option
@pass_app
def command(
    app: App, inputs, varies, reference, diff, flip, baseline, out, fmt, as_json, size, jobs, shard, sets
) -> None:
    """Compare SCENE across --vary settings, or image files A.png B.exr ..., in one sheet."""
    files = [p for p in inputs if format_of_suffix(p.suffix)]
    if files and len(files) != len(inputs):
        raise SceneError("compare takes one scene file, or image files (.png, .exr), not both")
    if files:
        if varies or reference or sets or size or flip:
            raise SceneError("--vary, --reference, --flip, --set and --size need a scene, not image files")
        default = files[0].with_name(f"{files[0].stem}_compare")
    else:
        if len(inputs) != 1:
            raise SceneError("compare takes one scene file (vary its settings with --vary)")
        if not varies:
            raise SceneError(
                "give at least one --vary key.path=v1,v2 (e.g. --vary shading.model=lambert,phong)"
            )
        default = inputs[0].with_name(f"{inputs[0].stem}_sheet")
    # Where the sheet (and its table) go is settled before anything renders, as in render.
    sheet_path, chosen, json_path = lighthouse.sheet_paths(out, fmt, default=default, table=as_json)
    part = parse_shard(shard) if shard is not None or not files else None
    if files:
        if shard is not None:
            raise SceneError("--shard splits a scene's cells, not image files")
        sheet = lighthouse.compare_files(files, diff=diff, baseline=baseline)
    else:
        cells = (app, inputs[0], list(varies), list(sets), size, reference, diff, baseline)
        cells += (keeps_floats(chosen), jobs)
        if part is not None:  # one part of an array job's cells, written for lighthouse merge
            click.echo(str(scene_part(*cells, part, sheet_path, flip=flip)))
            return
        sheet = compared(*cells, flip=flip)
    publish(app, sheet, sheet_path, chosen, json_path)
