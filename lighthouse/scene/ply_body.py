"""A PLY's body against its header (lighthouse/scene/ply_header.py): a binary body's exact size and
list lengths, an ascii body's rows and values, and every face's corners against the vertex count,
read with NumPy before trimesh reads the file. trimesh itself reads an ascii PLY's first rows
whatever follows (999 999 999 faces declared and one written render as one) and indexes vertices
with any corner (an IndexError)."""

from __future__ import annotations

from pathlib import Path
from typing import BinaryIO

import numpy as np

from lighthouse import limits
from lighthouse.errors import SceneError
from lighthouse.scene.mesh_text import lines, pieces
from lighthouse.scene.ply_header import Element, Header, first_lengths, row_type


def check_body(f: BinaryIO, path: Path, header: Header, shown: str, size: int) -> None:
    """Raise SceneError where the body of the PLY open in ``f`` is not what ``header`` declares."""
    if header.format == "ascii":
        _ascii(f, header, shown, size)
    else:
        _binary(f, path, header, shown, size)


def _corners(shown: str, counts: np.ndarray, flat: np.ndarray, vertices: int) -> None:
    """Faces of ``counts`` corners each, ``flat`` all their corners in order: at least 3 a face,
    whole numbers naming a vertex the file has."""
    few = np.flatnonzero(counts < 3)
    if len(few):
        k = int(few[0])
        raise SceneError(
            f"mesh file {shown}: its PLY face {k} has {counts[k]} corners; a face needs 3 or more"
        )
    _triangles(shown, int(np.sum(counts - 2, dtype=np.int64)))
    bad = np.flatnonzero((flat < 0) | (flat >= vertices) | (flat != np.floor(flat)))
    if len(bad):
        k = int(np.searchsorted(np.cumsum(counts), bad[0], side="right"))
        value = flat[bad[0]]
        shown_value = f"{int(value)}" if value == np.floor(value) else f"{value:g}"
        raise SceneError(
            f"mesh file {shown}: its PLY face {k} names vertex {shown_value}, and it has {vertices} "
            f"vertices (0 to {vertices - 1})"
        )


def _triangles(shown: str, count: int) -> None:
    if count > limits.MAX_MESH_FACES:
        raise SceneError(
            f"mesh file {shown}: its faces make {count} triangles, over the limit of {limits.MAX_MESH_FACES}"
        )


def _binary(f: BinaryIO, path: Path, header: Header, shown: str, size: int) -> None:
    endian = "<" if header.format == "binary_little_endian" else ">"
    at, layout = header.size, []
    for e in header.elements:
        if not e.rows:
            continue
        lengths = first_lengths(f, e, at, endian, size, shown)
        if lengths is None:
            raise SceneError(
                f"mesh file {shown} is truncated: its body ends before its first {e.name} "
                f"(its PLY header declares {header.counts()})"
            )
        layout.append((e, at, row_type(e, endian, lengths)))
        at += e.rows * layout[-1][2].itemsize
    for e, start, dtype in layout:  # in order: a misread length shifts every element after it
        if any(p.count is not None for p in e.properties):
            held = min(e.rows, max(0, size - start) // dtype.itemsize)  # the rows the file holds
            _binary_lists(path, e, start, dtype, held, shown, header.rows("vertex"))
    body, want = size - header.size, at - header.size
    if body != want:
        what = (
            f"is truncated: its body holds {body} of the {want} bytes"
            if body < want
            else f"is corrupt: its body is {body} bytes, {body - want} more than the {want} bytes"
        )
        raise SceneError(f"mesh file {shown} {what} its PLY header declares ({header.counts()})")


def _binary_lists(
    path: Path, e: Element, at: int, dtype: np.dtype, held: int, shown: str, vertices: int
) -> None:
    """trimesh reads every list of a binary element at its first row's length: a row of another
    length would be misread (the rows before the first such are where the layout puts them, so it
    is found exactly), and so is an error here; then, once the body's size is right, the corners."""
    if held == 0:
        return
    rows = np.memmap(path, dtype=dtype, mode="r", offset=at, shape=(held,))
    try:
        for p in e.properties:
            if p.count is None:
                continue
            n = rows[p.name]["n"]
            odd = np.flatnonzero(n != n[0])
            if len(odd):
                k = int(odd[0])
                raise SceneError(
                    f"mesh file {shown}: its PLY {e.name} {k} lists {n[k]} values in '{p.name}', and "
                    f"its first {n[0]}: trimesh reads a binary PLY's lists all at the first's length "
                    "(write it as ascii, or with one length)"
                )
        corners = e.index() if e.name == "face" and held == e.rows else None
        if corners is not None:
            idx = rows[corners.name]["i"]
            counts = np.full(e.rows, idx.shape[1], dtype=np.int64)
            if idx.shape[1] >= 3:  # else _corners names the face; the count first bounds the copy
                _triangles(shown, e.rows * (idx.shape[1] - 2))
            _corners(shown, counts, np.asarray(idx, dtype=np.float64).reshape(-1), vertices)
    finally:
        del rows


def _ascii_rows(f: BinaryIO, header: Header, shown: str, size: int) -> tuple[np.ndarray, np.ndarray]:
    """(byte offset, values) of each row of an ascii body, read in pieces: as many as the header
    declares, no blank row among them, and no more values than limits.MAX_MESH_TEXT_VALUES."""
    want = sum(e.rows for e in header.elements)
    starts, words, have, values, seen, blank = [], [], 0, 0, 0, None
    for offset, data in pieces(f, header.size, size):
        ls = lines(offset, data, shown)
        empty = ls.words == 0
        if empty.any() or blank is not None:
            first = int(np.argmax(empty)) if empty.any() else len(empty)
            after = (blank is not None and not empty.all()) or (~empty[first:]).any()
            if after:  # a blank row is read as a row of no values: only trailing ones are harmless
                at = blank if blank is not None else seen + first
                raise SceneError(f"mesh file {shown}: line {header.lines + 1 + at} of its PLY body is blank")
            blank = seen + first if blank is None else blank
        seen += len(empty)
        kept = ls.words[~empty]
        have, values = have + len(kept), values + int(kept.sum())
        if have > want:
            raise SceneError(
                f"mesh file {shown} is corrupt: its body holds more than the {want} rows its PLY header "
                f"declares ({header.counts()})"
            )
        if values > limits.MAX_MESH_TEXT_VALUES:
            raise SceneError(
                f"mesh file {shown}: its PLY body holds more than {limits.MAX_MESH_TEXT_VALUES} values "
                "(the limit)"
            )
        starts.append(ls.starts[~empty])
        words.append(kept)
    if have < want:
        raise SceneError(
            f"mesh file {shown} is truncated: its body holds {have} of the {want} rows its PLY header "
            f"declares ({header.counts()})"
        )
    return np.concatenate(starts or [np.zeros(0, np.int64)]), np.concatenate(words or [np.zeros(0, np.int64)])


def _ascii(f: BinaryIO, header: Header, shown: str, size: int) -> None:
    """Each element's rows hold the values its properties call for; the lists' lengths, and the
    faces' corners, are read for the elements with lists (a row of single values is counted only:
    trimesh refuses one that is not numbers itself)."""
    starts, words = _ascii_rows(f, header, shown, size)
    first = 0
    for e in header.elements:
        end = first + e.rows
        line = header.lines + 1 + first
        if e.rows and all(p.count is None for p in e.properties):
            bad = np.flatnonzero(words[first:end] != len(e.properties))
            if len(bad):
                k = int(bad[0])
                raise SceneError(
                    f"mesh file {shown}: line {line + k} (its PLY {e.name} {k}) holds {words[first + k]} "
                    f"values, and its header's {e.name} properties call for {len(e.properties)}"
                )
        elif e.rows:
            f.seek(int(starts[first]))
            block = f.read((int(starts[end]) if end < len(starts) else size) - int(starts[first]))
            vals = _numbers(block, starts[first:end] - starts[first], line, e, shown)
            _ascii_element(e, vals, words[first:end], line, shown, header.rows("vertex"))
        first = end


def _numbers(block: bytes, offsets: np.ndarray, line: int, e: Element, shown: str) -> np.ndarray:
    """The values of an element's rows (``offsets``: each row's start in ``block``). Integers parse
    seven times faster than floats, so they are tried first; a row that is not numbers is found by
    halving (NumPy 2 only says that one is not)."""
    for dtype in (np.int64, np.float64):
        try:
            return np.fromstring(block, dtype=dtype, sep=" ")
        except ValueError:
            continue
    lo, hi = 0, len(offsets)  # the bad row is in [lo, hi)
    while hi - lo > 1:
        mid = (lo + hi) // 2
        try:
            np.fromstring(block[offsets[lo] : offsets[mid]], sep=" ")
            lo = mid
        except ValueError:
            hi = mid
    raise SceneError(
        f"mesh file {shown}: line {line + lo} (its PLY {e.name} {lo}) holds a value that is not a number"
    )


def _ascii_element(
    e: Element, vals: np.ndarray, words: np.ndarray, line: int, shown: str, vertices: int
) -> None:
    """One element's rows (``line``: the first's line in the file), walked property by property for
    every row at once: each list's length read where the row's earlier values end."""
    ends = np.cumsum(words)
    at, short, corners = ends - words, np.zeros(len(words), dtype=bool), None
    for p in e.properties:
        short |= at >= ends
        if p.count is None:
            at = at + 1
            continue
        n = np.where(short, 0, vals[np.minimum(at, len(vals) - 1)])
        odd = np.flatnonzero((n < 0) | (n != np.floor(n)))
        if len(odd):
            k = int(odd[0])
            raise SceneError(
                f"mesh file {shown}: line {line + k} (its PLY {e.name} {k}) lists {n[k]:g} values "
                f"in '{p.name}'"
            )
        n = n.astype(np.int64)
        if e.name == "face" and p is e.index():
            corners = (at + 1, n)
        at = at + 1 + n
    bad = np.flatnonzero(short | (at != ends))
    if len(bad):
        k = int(bad[0])
        want = "more" if short[k] or at[k] > ends[k] else f"{at[k] - ends[k] + words[k]}"
        raise SceneError(
            f"mesh file {shown}: line {line + k} (its PLY {e.name} {k}) holds {words[k]} values, and its "
            f"header's {e.name} properties call for {want}"
        )
    if corners is not None:
        start, n = corners
        offsets = np.repeat(start - np.cumsum(n) + n, n) + np.arange(int(n.sum()))
        _corners(shown, n, vals[offsets], vertices)
