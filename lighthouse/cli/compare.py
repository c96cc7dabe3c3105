"""``lighthouse compare``: one scene across settings (or image files) laid out in a labelled sheet,
with the exact reference, errors, times and difference heat maps."""

from __future__ import annotations

import json
from pathlib import Path

import click

from lighthouse.cli.app import App, pass_app
from lighthouse.cli.options import allow_read_option, jobs_option, progress, set_option
from lighthouse.errors import SceneError
from lighthouse.output.formats import DEFAULT, NAMES, format_of_suffix, keeps_floats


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
    app: App, inputs, varies, reference, diff, baseline, out, fmt, as_json, size, jobs, shard, sets
) -> None:
    """Compare SCENE across --vary settings, or image files A.png B.exr ..., in one sheet."""
    from lighthouse.output.targets import Target, check_replaceable, file_target

    files = [p for p in inputs if format_of_suffix(p.suffix)]
    if files and len(files) != len(inputs):
        raise SceneError("compare takes one scene file, or image files (.png, .exr), not both")
    if files:
        if varies or reference or sets or size:
            raise SceneError("--vary, --reference, --set and --size need a scene, not image files")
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
    target = file_target(out, fmt) if out else Target(default, fmt, append=True)  # default: the suffix added
    sheet_path, chosen = target.final(DEFAULT)
    json_path = sheet_path.with_suffix(".json") if as_json else None
    if json_path is not None:
        check_replaceable(json_path)
    part = None
    if shard is not None or not files:
        from lighthouse.shards import parse_shard

        part = parse_shard(shard)
    if files:
        from lighthouse.jobs.comparison import file_sheet

        if shard is not None:
            raise SceneError("--shard splits a scene's cells, not image files")
        sheet, table = file_sheet(files, diff, baseline)
    else:
        # The sheet's cells, whether this process renders them all or one part of them (--shard).
        cells = (
            app,
            inputs[0],
            list(varies),
            list(sets),
            size,
            reference,
            diff,
            baseline,
            keeps_floats(chosen),
            jobs,
        )
        if part is not None:
            click.echo(str(scene_part(*cells, part, sheet_path)))
            return
        sheet, table = scene_sheet(*cells)
    publish(app, sheet, table, sheet_path, chosen, json_path)


def _cells(items):
    """The cells, with a progress bar on a terminal."""
    with progress(items, "cells") as bar:
        yield from bar


def _sweep(
    app: App, scene_path: Path, varies, sets, size, reference, diff, baseline, floats, jobs, part=None
):
    """(the sweep's result, the renderer's description, the overrides): the cells rendered."""
    from lighthouse.cli.render import parse_size
    from lighthouse.frame import Session
    from lighthouse.jobs.sweep import sweep

    overrides = sets + ([f"render.size={parse_size(size)}"] if size else [])

    with Session(app.backend) as session:
        result = sweep(
            session, scene_path, varies, overrides, reference is not None, diff, baseline, _cells,
            app.traceback, floats, jobs, part,
        )  # fmt: skip
        info = session.gpu_info()
    for w in dict.fromkeys(w for c in result.cells.values() for w in c.warnings):
        app.warn(w)
    return result, info, overrides


def scene_part(
    app, scene_path, varies, sets, size, reference, diff, baseline, floats, jobs, part, sheet_path
):
    """One part of an array job's comparison: its cells rendered, written for lighthouse merge."""
    from lighthouse.jobs.sweep_parts import part_path, write_part

    result, info, overrides = _sweep(
        app, scene_path, varies, sets, size, reference, diff, baseline, floats, jobs, part
    )
    meta = {
        "scene": str(Path(scene_path).resolve()),
        "varies": varies,
        "overrides": [str(o) for o in overrides],
        "reference": reference is not None,
        "diff": diff,
        "baseline": baseline,
        "shard": [part.index, part.count],
    }
    return write_part(result, part_path(sheet_path, part.index, part.count), meta, info)


def scene_sheet(
    app: App, scene_path: Path, varies, sets, size, reference, diff, baseline, floats=False, jobs: int = 1
):
    """The sheet and its table, made by the Python API's compare (lighthouse/api.py)."""
    from lighthouse.api import Session, compare
    from lighthouse.cli.render import parse_size

    overrides = sets + ([f"render.size={parse_size(size)}"] if size else [])

    with Session(app.backend) as session:
        sheet = compare(
            scene_path, varies, reference=reference is not None, diff=diff, baseline=baseline,
            set=overrides, session=session, jobs=jobs, keep_floats=floats, progress=_cells,
            raise_errors=app.traceback,
        )  # fmt: skip
    for w in sheet.warnings:
        app.warn(w)
    return sheet._sheet, sheet.table


def publish(app: App, sheet, table: dict, sheet_path: Path, chosen: str, json_path: Path | None) -> None:
    """The sheet and its table written (a signal once the sheet is written waits for its table),
    their paths printed, and each failed cell an error (exit 1: the sheet has its error tile)."""
    from lighthouse.output.atomic import atomic_path
    from lighthouse.output.sheet_file import write_sheet
    from lighthouse.signals import held

    with held():
        write_sheet(sheet, sheet_path, chosen)
        click.echo(str(sheet_path))
        if json_path is not None:
            with atomic_path(json_path) as tmp:
                tmp.write_text(json.dumps(table, indent=2) + "\n")
            click.echo(str(json_path))
    failed = [c for c in table["cells"] if c.get("failed")]
    for c in failed:
        app.error(f"cell {c['label']}: {c['failed']}")
    if failed:
        app.fail(1)
