"""``lighthouse compare``: one scene across settings (or image files) laid out in a labelled sheet,
with the exact reference, errors, times and difference heat maps."""

from __future__ import annotations

import json
from pathlib import Path

import click

from lighthouse.cli.app import App, pass_app
from lighthouse.cli.options import progress, set_option
from lighthouse.errors import SceneError
from lighthouse.output.formats import NAMES, format_of_suffix


@click.command("compare")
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
@set_option
@pass_app
def command(app: App, inputs, varies, reference, diff, baseline, out, fmt, as_json, size, sets) -> None:
    """Compare SCENE across --vary settings, or image files A.png B.exr ..., in one sheet."""
    from lighthouse.output.atomic import atomic_path
    from lighthouse.output.targets import Target, check_replaceable, file_target
    from lighthouse.signals import held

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
    sheet_path, chosen = target.final("png")
    json_path = sheet_path.with_suffix(".json") if as_json else None
    if json_path is not None:
        check_replaceable(json_path)
    if files:
        sheet, table = file_sheet(files, diff, baseline)
    else:
        sheet, table = scene_sheet(app, inputs[0], list(varies), list(sets), size, reference, diff, baseline)
    with held():  # a signal once the sheet is written waits for its table too
        _write(sheet, sheet_path, chosen)
        click.echo(str(sheet_path))
        if json_path is not None:
            with atomic_path(json_path) as tmp:
                tmp.write_text(json.dumps(table, indent=2) + "\n")
            click.echo(str(json_path))
    failed = [c for c in table["cells"] if c.get("failed")]
    for c in failed:
        app.error(f"cell {c['label']}: {c['failed']}")
    if failed:
        app.fail(1)  # the sheet was written, with an error tile per failed cell (its status in the JSON)


def scene_sheet(app: App, scene_path: Path, varies, sets, size, reference, diff, baseline):
    from lighthouse import __version__
    from lighthouse.cli.render import parse_size
    from lighthouse.output.heatmap import nice_scale
    from lighthouse.output.sheet import Cell, Grid, Sheet
    from lighthouse.render import Session
    from lighthouse.render.sweep import sweep

    overrides = sets + ([f"render.size={parse_size(size)}"] if size else [])
    with Session(app.backend) as session:

        def cells(items):
            with progress(items, "cells") as bar:
                yield from bar

        result = sweep(
            session, scene_path, varies, overrides, reference is not None, diff, baseline, cells,
            app.traceback,
        )
        info = session._gpu.info() if session._gpu else {"GL_RENDERER": "?", "backend": "?"}
    v = result.varies
    rows_v, cols_v = (v[0], v[1]) if len(v) > 1 else (None, v[0])
    extra = v[2:]
    grids, table = [], []
    from lighthouse.scene.vary import cell_overrides

    for extra_index in cell_overrides(extra) if extra else [()]:
        heading = ", ".join(e.assignment(i) for e, i in zip(extra, extra_index, strict=True)) or None
        row_range = range(len(rows_v.values)) if rows_v else [None]
        cells = []
        for r in row_range:
            row = []
            for c in range(len(cols_v.values)):
                index = ((r,) if rows_v else ()) + (c,) + tuple(extra_index)
                res = result.cells[index]
                # One setting a line, by its last key: the headers carry the full paths.
                label = "\n".join(f"{k.rsplit('.', 1)[-1]}={val}" for k, val in res.settings.items())
                notes = []
                if res.stats is not None:
                    notes.append(res.stats.short() + " steps")
                if res.seconds is not None:
                    notes.append(f"{res.seconds * 1000:.1f} ms")
                row.append(Cell(res.image, label, tuple(notes), res.failed, res.diff))
                table.append(
                    {
                        "label": ", ".join(f"{k}={val}" for k, val in res.settings.items()),
                        "settings": res.settings,
                        "failed": res.failed,
                        "exit_code": res.exit_code,
                        "render_s": res.seconds,
                        "error": res.stats.as_dict() if res.stats else None,
                        "left_out": [{"key": o.key, "reason": o.reason} for o in res.left_out],
                    }
                )
            if reference is not None:
                first = result.cells[((r,) if rows_v else ()) + (0,) + tuple(extra_index)]
                row.append(
                    Cell(
                        first.reference,
                        "exact reference (NumPy ray caster)",
                        ("each cell's error is against its own settings' reference",)
                        if rows_v is None and len(cells) == 0
                        else (),
                    )
                )
            cells.append(row)
        col_headers = list(cols_v.texts) + (["exact reference"] if reference else [])
        col_headers = [f"{cols_v.key}={h}" if h != "exact reference" else h for h in col_headers]
        row_headers = [f"{rows_v.key}={t}" for t in rows_v.texts] if rows_v else [""]
        grids.append(Grid(heading, row_headers, col_headers, cells))
    diffs = [c.diff for c in result.cells.values() if c.diff is not None]
    scale = nice_scale(max(float(d.max()) for d in diffs)) if diffs else None
    w, h = result.size
    footer = (
        f"{info['GL_RENDERER']} via {info['backend']} | {w}x{h} | {len(result.cells)} cells in "
        f"{result.seconds:.2f} s | lighthouse {__version__}"
    )
    notes = result.footnotes()
    for w in dict.fromkeys(w for c in result.cells.values() for w in c.warnings):
        app.warn(w)
    return Sheet(result.name, grids, footer, scale, footnotes=tuple(notes)), {
        "scene": str(scene_path),
        "notes": notes,
        "cells": table,
        "total_s": result.seconds,
    }


def _read_exr_within_budget(path: Path):
    """An EXR file's pixels, its header's size checked against the pixel budget before decoding."""
    import OpenEXR

    from lighthouse import limits
    from lighthouse.output.images import read_exr

    limits.check_regular_file(path, "image", limits.MAX_MESH_FILE_BYTES)
    with OpenEXR.File(str(path), header_only=True) as f:
        lo, hi = f.header()["dataWindow"]
    problem = limits.pixels_problem(int(hi[0] - lo[0] + 1), int(hi[1] - lo[1] + 1))
    if problem is not None:
        raise SceneError(f"cannot read image {path}: {problem}")
    return read_exr(path)


def _read_image(path: Path):
    import numpy as np

    from lighthouse.output.encode import srgb_to_linear
    from lighthouse.scene.images import read_image

    if path.suffix.lower() == ".exr":
        try:
            image = _read_exr_within_budget(path)
        except SceneError:
            raise
        except Exception as exc:  # OpenEXR raises plain Exceptions for unreadable files
            raise SceneError(f"cannot read image {path}: {exc}") from None
        if image.shape[-1] == 3:
            image = np.concatenate([image, np.ones_like(image[..., :1])], -1)
        return image.astype(np.float32)
    rgba = read_image(path).astype(np.float64) / 255.0
    return np.concatenate([srgb_to_linear(rgba[..., :3]), rgba[..., 3:]], -1).astype(np.float32)


def file_sheet(files: list[Path], diff: bool, baseline: str | None):
    from lighthouse import __version__
    from lighthouse.metrics import difference, error_stats
    from lighthouse.output.heatmap import nice_scale
    from lighthouse.output.sheet import Cell, Grid, Sheet

    images, failures = [], {}
    for p in files:  # an unreadable file is its own error tile; the others are still compared
        try:
            images.append(_read_image(p))
        except SceneError as exc:
            images.append(None)
            failures[p] = str(exc)
    base_path = Path(baseline) if baseline else next((p for p in files if p not in failures), files[0])
    base = images[files.index(base_path)] if base_path in files else _read_image(base_path)
    if base is None:
        raise SceneError(failures[base_path])  # nothing to compare against
    for p, img in zip(files, images, strict=True):
        if img is not None and img.shape[:2] != base.shape[:2]:
            raise SceneError(
                f"{p}: {img.shape[1]}x{img.shape[0]}, but {base_path} is "
                f"{base.shape[1]}x{base.shape[0]}: images must be the same size (lighthouse does not "
                "resize them)"
            )
    cells, table = [], []
    for p, img in zip(files, images, strict=True):
        if img is None:
            cells.append(Cell(None, p.name, (), failures[p], None))
            failed = {"failed": failures[p], "exit_code": 2, "error": None}
            table.append({"label": p.name, "file": str(p), **failed})
            continue
        stats = error_stats(img, base, erode=0) if (diff or baseline) else None
        notes = (f"vs {base_path.name}: {stats.short()} steps",) if stats and p != base_path else ()
        cells.append(Cell(img, p.name, notes, None, difference(img, base) if diff else None))
        table.append(
            {"label": p.name, "file": str(p), "failed": None, "error": stats.as_dict() if stats else None}
        )
    diffs = [c.diff for c in cells if c.diff is not None]
    scale = nice_scale(max(float(d.max()) for d in diffs)) if diffs else None
    h, w = base.shape[:2]
    sheet = Sheet(
        " vs ".join(p.name for p in files),
        [Grid(None, [""], [""] * len(cells), [cells])],
        f"{len(files)} images, {w}x{h}, EXR shown sRGB-encoded like PNG output | lighthouse {__version__}",
        scale,
    )
    return sheet, {"files": [str(p) for p in files], "cells": table}


def _write(sheet, target: Path, fmt: str) -> None:
    from lighthouse import __version__
    from lighthouse.errors import RenderError, written_error
    from lighthouse.output.images import save_png, write_exr
    from lighthouse.output.sheet import draw, float_grid, layout

    lay = layout(sheet)
    try:
        if fmt == "exr":
            write_exr(float_grid(sheet, lay), target)
        else:
            save_png(draw(sheet, lay), target, {"Software": f"lighthouse {__version__}"})
    except OSError as exc:  # a read-only folder, a file where a folder must be, ...
        raise RenderError(f"cannot write the sheet {target}: {written_error(exc)}") from None
