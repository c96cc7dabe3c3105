"""A comparison split into array-job parts (issue #13): ``compare --shard K/N`` renders the cells of
part K and writes them as a part file; ``lighthouse merge`` joins the N parts into the sheet and its
table, as one ``compare`` would have made them.

A part file is an ``.npz`` of plain arrays (no pickles: a part read back is outside input) and one
JSON document: the comparison it belongs to (scene, varied keys, overrides, reference, diff,
baseline, the part), and each cell's settings, figures and failure. Cells are dealt to parts by
their order (part = rank mod N); with a baseline, whole rows of cells sharing it, since a cell's
difference map is taken against its baseline's float image in the same process.
"""

from __future__ import annotations

import json
from dataclasses import asdict
from pathlib import Path

import numpy as np

from lighthouse import __version__
from lighthouse.errors import SceneError
from lighthouse.shards import check_parts

KIND = "lighthouse compare part"


def part_path(sheet_path: Path, index: int, count: int) -> Path:
    return sheet_path.with_name(f"{sheet_path.stem}.part-{index}-of-{count}.npz")


def write_part(result, path: Path, meta: dict, info: dict) -> Path:
    """The rendered cells of ``result`` (a Sweep of one part) written to ``path`` atomically."""
    from lighthouse.output.atomic import atomic_path

    arrays: dict[str, np.ndarray] = {}
    cells = []
    for n, (index, cell) in enumerate(result.cells.items()):
        for name in ("image", "diff", "reference"):
            value = getattr(cell, name)
            if value is not None:
                arrays[f"{name}_{n}"] = value
        cells.append(
            {
                "index": list(index),
                "settings": cell.settings,
                "failed": cell.failed,
                "exit_code": cell.exit_code,
                "seconds": cell.seconds,
                "stats": cell.stats.as_dict() if cell.stats else None,
                "no_reference": cell.no_reference,
                "left_out": [asdict(o) for o in cell.left_out],
                "warnings": list(cell.warnings),
            }
        )
    document = {
        **meta,
        "kind": KIND,
        "version": __version__,
        "info": info,
        "name": result.name,
        "size": list(result.size),
        "seconds": result.seconds,
        "cells": cells,
    }
    arrays["meta"] = np.frombuffer(json.dumps(document).encode(), np.uint8)
    with atomic_path(path) as tmp, open(tmp, "wb") as f:
        np.savez(f, **arrays)
    return path


def _read(path: Path) -> tuple[dict, dict]:
    try:
        with np.load(path, allow_pickle=False) as data:
            arrays = {k: data[k] for k in data.files}
        document = json.loads(arrays.pop("meta").tobytes().decode())
    except (OSError, ValueError, KeyError, UnicodeDecodeError) as exc:
        raise SceneError(f"{path}: not a compare part file ({exc})") from None
    if not isinstance(document, dict) or document.get("kind") != KIND:
        raise SceneError(f"{path}: not a compare part file (made by compare --shard K/N)")
    return document, arrays


SAME = ("scene", "varies", "overrides", "reference", "diff", "baseline", "version")


def merge(paths: list[Path]):
    """(Sweep, info, scene path, reference) of the N parts in ``paths``: every part of one
    comparison exactly once, every cell exactly once; else an error naming what is wrong."""
    from lighthouse.metrics import ErrorStats
    from lighthouse.render.sweep import CellResult, Sweep
    from lighthouse.scene.vary import LeftOut, cell_overrides, parse_vary

    parts = [(_read(p), p) for p in paths]
    (first, _), first_path = parts[0]
    for (doc, _), p in parts[1:]:
        for key in SAME:
            if doc.get(key) != first.get(key):
                raise SceneError(f"{p}: another comparison than {first_path} ({key} differs)")
    check_parts([tuple(doc["shard"]) for (doc, _), _ in parts])
    varies = [parse_vary(v) for v in first["varies"]]
    result = Sweep(varies)
    result.name, result.size = first["name"], tuple(first["size"])
    for (doc, arrays), _ in parts:
        result.seconds += doc["seconds"]
        for n, c in enumerate(doc["cells"]):
            index = tuple(c["index"])
            if index in result.cells:
                raise SceneError(f"merge: cell {index} is in two parts")
            cell = CellResult(index, c["settings"], failed=c["failed"], exit_code=c["exit_code"])
            cell.seconds, cell.warnings = c["seconds"], tuple(c["warnings"])
            cell.stats = ErrorStats(**c["stats"]) if c["stats"] else None
            cell.no_reference = c.get("no_reference")
            cell.left_out = tuple(LeftOut(**o) for o in c["left_out"])
            cell.image, cell.diff, cell.reference = (
                arrays.get(f"{k}_{n}") for k in ("image", "diff", "reference")
            )
            result.cells[index] = cell
    expected = set(cell_overrides(varies))
    if set(result.cells) != expected:
        raise SceneError(f"merge: {len(expected - set(result.cells))} cells missing from the parts")
    result.cells = {i: result.cells[i] for i in cell_overrides(varies)}  # the sheet's order
    return result, first["info"], Path(first["scene"]), "analytic" if first["reference"] else None
