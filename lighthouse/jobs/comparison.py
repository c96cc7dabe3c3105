"""A comparison laid out as a sheet: a sweep's grids of cells (labels, errors, render times, the
reference column, the footer), or image files read within the pixel budget; each with the table
``compare --json`` writes."""

from __future__ import annotations

from pathlib import Path

from lighthouse import __version__
from lighthouse.errors import SceneError
from lighthouse.jobs.sweep import Sweep
from lighthouse.output.heatmap import nice_scale
from lighthouse.output.sheet import Cell, Grid, Sheet
from lighthouse.scene.vary import cell_overrides


def sweep_sheet(result: Sweep, info: dict, scene_path: Path, reference) -> tuple[Sheet, dict]:
    """(the sheet, its JSON table) of a finished sweep; ``info`` names the renderer in the footer."""
    v = result.varies
    rows_v, cols_v = (v[0], v[1]) if len(v) > 1 else (None, v[0])
    extra = v[2:]
    grids, table = [], []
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
                    outlines = ", outline left out" if res.outline_pixels else ""
                    notes.append(res.stats.short() + " steps" + outlines)
                if res.no_reference is not None:
                    notes.append(res.no_reference)
                if res.seconds is not None:
                    notes.append(time_note(res.seconds))
                row.append(Cell(res.image, label, tuple(notes), res.failed, res.diff))
                table.append(
                    {
                        "label": ", ".join(f"{k}={val}" for k, val in res.settings.items()),
                        "settings": res.settings,
                        "failed": res.failed,
                        "exit_code": res.exit_code,
                        "render_s": res.seconds,
                        "error": res.stats.as_dict() if res.stats else None,
                        "no_reference": res.no_reference,
                        "outline_pixels_left_out": res.outline_pixels,
                        "left_out": [{"key": o.key, "reason": o.reason} for o in res.left_out],
                    }
                )
            if reference is not None:
                first = result.cells[((r,) if rows_v else ()) + (0,) + tuple(extra_index)]
                note = (
                    ("each cell's error is against its own settings' reference",)
                    if rows_v is None and len(cells) == 0
                    else ()
                )
                if first.no_reference is not None:  # an empty tile, saying why
                    note = (first.no_reference,)
                row.append(Cell(first.reference, "exact reference (NumPy ray caster)", note))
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
    return Sheet(result.name, grids, footer, scale, footnotes=tuple(notes)), {
        "scene": str(scene_path),
        "notes": notes,
        "cells": table,
        "total_s": result.seconds,
    }


def read_compared_image(path: Path):
    """An image file as linear float RGBA, by its format's reader (any suffix the table does not
    name is read as 8-bit, by Pillow)."""
    from lighthouse.output.formats import FORMATS, format_of_suffix

    return FORMATS[format_of_suffix(path.suffix) or "png"].read(path)


def file_sheet(files: list[Path], diff: bool, baseline: str | None):
    from lighthouse import __version__
    from lighthouse.metrics import difference, error_stats
    from lighthouse.output.heatmap import nice_scale
    from lighthouse.output.sheet import Cell, Grid, Sheet

    images, failures = [], {}
    for p in files:  # an unreadable file is its own error tile; the others are still compared
        try:
            images.append(read_compared_image(p))
        except SceneError as exc:
            images.append(None)
            failures[p] = str(exc)
    base_path = Path(baseline) if baseline else next((p for p in files if p not in failures), files[0])
    base = images[files.index(base_path)] if base_path in files else read_compared_image(base_path)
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


def time_note(seconds: float) -> str:
    """A cell's render time as one word (a no-break space): it never wraps, so a sheet's layout does
    not depend on how long its cells took ("9.8 ms" on one line of a narrow cell, "12.3 ms" on two)."""
    return f"{seconds * 1000:.1f}\u00a0ms"
