"""A comparison split into array-job parts (issue #13): ``compare --shard K/N`` renders the cells of
part K and writes them as a part file; ``lighthouse merge`` joins the N parts into the sheet and its
table, as one ``compare`` would have made them.

A part file is an ``.npz`` of plain arrays (no pickles: a part read back is outside input) and one
JSON document: the comparison it belongs to (scene, varied keys, overrides, reference, diff,
baseline, the part), and each cell's settings, figures and failure. Cells are dealt to parts by
their order (part = rank mod N); with a baseline, whole rows of cells sharing it, since a cell's
difference map is taken against its baseline's float image in the same process.

A part read back comes from other machines: outside input (issue #22). ``merge`` reads each in
three steps, so that nothing is allocated for what a part merely claims: the file, its zip and its
JSON checked against their schema with every array's header (lighthouse/jobs/part_arrays.py,
part_meta.py); then the parts together (one comparison, every shard once, every cell once, the sheet
within its budget); only then the arrays' data, each refused if not finite.
"""

from __future__ import annotations

import json
import re
from dataclasses import asdict, dataclass
from pathlib import Path

import numpy as np

from lighthouse import __version__, limits
from lighthouse.errors import SceneError
from lighthouse.jobs.part_arrays import Archive, Header
from lighthouse.jobs.part_meta import KIND, Meta, check_meta
from lighthouse.part_schema import MAX_PART_JSON_BYTES, Where, each_part_once, read_json, same

ARRAY = re.compile(r"(image|diff|reference)_(0|[1-9][0-9]{0,9})")  # of cell N, as write_part names them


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
                "outline_pixels": cell.outline_pixels,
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


@dataclass(frozen=True)
class _Part:
    """A part file checked, its arrays' headers read and checked, their data not yet read."""

    path: Path
    meta: Meta
    headers: dict[str, Header]
    floats: bool | None  # float images, 8-bit tiles, or (every cell failed) no image at all

    @property
    def where(self) -> Where:
        return Where(self.path, "meta")


def _expected(kind: str, size: tuple[int, int]) -> dict[tuple, np.dtype]:
    """The (shape, dtype) an array of this kind may have in a cell of ``size``."""
    w, h = size
    if kind == "diff":
        return {(h, w): np.dtype(np.float16)}
    return {(h, w, 3): np.dtype(np.uint8), (h, w, 4): np.dtype(np.float32)}


def _check_arrays(path: Path, meta: Meta, headers: dict[str, Header]) -> bool | None:
    """Each array's header against its cell: a known name, the part's options, the cell's shape
    and dtype (so the bytes it claims are those of one cell); each cell that did not fail has its
    image. Returns whether the images are floats (None: no image)."""
    floats: set[bool] = set()
    count = len(meta.cells)
    for name, header in headers.items():
        at = Where(path).at(name)
        m = ARRAY.fullmatch(name)
        if m is None or int(m[2]) >= count:
            raise at.error(
                f"not an array of this part (its arrays are meta and image_N, diff_N, reference_N of its "
                f"{count} cells)"
            )
        kind, n = m[1], int(m[2])
        if kind != "image" and not meta.doc[kind]:
            raise at.error(f"a {kind} array in a part made without --{kind}")
        if kind != "image" and f"image_{n}" not in headers:
            raise at.error(f"a {kind} array for cell {n}, which has no image_{n}")
        shapes = _expected(kind, meta.size)
        if shapes.get(header.shape) != header.dtype:
            wanted = " or ".join(f"{s} {d}" for s, d in shapes.items())
            raise at.error(
                f"shape {header.shape} {header.dtype} ({header.nbytes()} bytes), expected {wanted} "
                f"for a {meta.size[0]}x{meta.size[1]} cell"
            )
        if kind != "diff":
            floats.add(header.dtype == np.float32)
    if len(floats) > 1:
        raise Where(path).error("float images beside 8-bit tiles: a part holds one or the other")
    for n, cell in enumerate(meta.cells):
        if cell["failed"] is None and f"image_{n}" not in headers:
            raise (
                Where(path, "meta")
                .at("cells")
                .at(n)
                .error(f"no image_{n} array for a cell that did not fail")
            )
    return floats.pop() if floats else None


def _open(path: Path) -> _Part:
    with Archive(path) as archive:
        if "meta" not in archive.members:
            raise Where(path).error("not a compare part file (no meta array: made by compare --shard K/N)")
        where = Where(path, "meta")
        meta = check_meta(read_json(archive.read_bytes("meta", MAX_PART_JSON_BYTES), where), where)
        headers = {name: archive.header(name) for name in archive.members if name != "meta"}
    return _Part(path, meta, headers, _check_arrays(path, meta, headers))


def _cell_count(varies, given: int) -> int:
    """The comparison's number of cells, counted no further than past ``given``."""
    total = 1
    for v in varies:
        total *= len(v.values)
        if total > given:
            break
    return total


def _together(parts: list[_Part], floats: bool | None) -> int:
    """The parts checked as one comparison's, before any array is read: every shard once, every cell
    once, the sheet within its memory budget. Returns the number of cells."""
    first = parts[0]
    same([(p.where, p.meta.doc) for p in parts], SAME, "comparison")
    each_part_once([(p.where, p.meta.shard) for p in parts])
    holder: dict[tuple, Path] = {}
    for p in parts:
        for n, cell in enumerate(p.meta.cells):
            index = tuple(cell["index"])
            if index in holder:
                other = "this part" if holder[index] == p.path else str(holder[index])
                raise (
                    p.where.at("cells").at(n).at("index").error(f"the cell {list(index)} is also in {other}")
                )
            holder[index] = p.path
    count = _cell_count(first.meta.varies, len(holder))
    if count != len(holder):
        raise SceneError(f"merge: {count - len(holder)} cells missing from the parts")
    kinds = {p.floats for p in parts} - {None}
    if floats and False in kinds:
        tiles = next(p for p in parts if p.floats is False)
        raise Where(tiles.path).error(
            "8-bit tiles, made for a PNG sheet: an EXR sheet needs parts made with -o NAME.exr"
        )
    doc = first.meta.doc
    keep = bool(floats) or True in kinds
    problem = limits.sheet_problem([first.meta.size] * count, doc["reference"], doc["diff"], keep)
    if problem:
        raise first.where.at("size").error(problem)
    return count


def _arrays(part: _Part) -> dict[str, np.ndarray]:
    """A part's arrays, read now that every check has passed; an image, reference or difference
    that is not finite (or a negative difference) is refused."""
    with Archive(part.path) as archive:
        arrays = {name: archive.read(name, header) for name, header in part.headers.items()}
    for name, a in arrays.items():
        if a.dtype == np.uint8:
            continue
        bad = int(a.size - np.count_nonzero(np.isfinite(a)))
        if bad:
            raise (
                Where(part.path)
                .at(name)
                .error(f"{bad} of {a.size} values are NaN or infinite: a part's images are finite")
            )
        if name.startswith("diff_") and (a < 0).any():
            raise Where(part.path).at(name).error("negative differences: a difference map is at least 0")
    return arrays


SAME = ("scene", "varies", "overrides", "reference", "diff", "baseline", "version", "name", "size")


def merge(paths: list[Path], floats: bool | None = None):
    """(Sweep, info, scene path, reference) of the N parts in ``paths``: every part of one
    comparison exactly once, every cell exactly once; else an error naming the part and the field
    that is wrong. ``floats``: the sheet is EXR, which needs the parts' float images."""
    from lighthouse.jobs.sweep import CellResult, Sweep
    from lighthouse.metrics import ErrorStats
    from lighthouse.scene.vary import LeftOut, cell_overrides

    parts = [_open(Path(p)) for p in paths]
    _together(parts, floats)
    first = parts[0].meta
    result = Sweep(first.varies)
    result.name, result.size = first.doc["name"], first.size
    for part in parts:
        arrays = _arrays(part)
        result.seconds += part.meta.doc["seconds"]
        for n, c in enumerate(part.meta.cells):
            index = tuple(c["index"])
            cell = CellResult(index, c["settings"], failed=c["failed"], exit_code=c["exit_code"])
            cell.seconds, cell.warnings = c["seconds"], tuple(c["warnings"])
            cell.stats = ErrorStats(**c["stats"]) if c["stats"] else None
            cell.no_reference, cell.outline_pixels = c["no_reference"], c["outline_pixels"]
            cell.left_out = tuple(LeftOut(**o) for o in c["left_out"])
            cell.image, cell.diff, cell.reference = (
                arrays.get(f"{k}_{n}") for k in ("image", "diff", "reference")
            )
            result.cells[index] = cell
    result.cells = {i: result.cells[i] for i in cell_overrides(first.varies)}  # the sheet's order
    doc = first.doc
    return result, doc["info"], Path(doc["scene"]), "analytic" if doc["reference"] else None
