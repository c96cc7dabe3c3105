"""What a PLY's, an OFF's or an OBJ's own text says it holds, checked against what it holds before
trimesh reads it: a PLY's declared counts against its body and its face corners against its vertex
count (ply_header.py, ply_body.py); an OFF's counts against its rows; an OBJ's vertices, triangles,
parts and material switches counted, so that reading it costs no more than its size allows. Every
count is held to the mesh budget (limits.MAX_MESH_VERTICES, MAX_MESH_FACES) before trimesh
allocates anything: a few bytes that declare a billion faces are refused in milliseconds."""

from __future__ import annotations

import os
import re
from pathlib import Path

import numpy as np

from lighthouse import limits
from lighthouse.errors import SceneError
from lighthouse.scene.mesh_text import lines, pieces
from lighthouse.scene.obj_cost import ObjCount
from lighthouse.scene.ply_body import check_body
from lighthouse.scene.ply_header import read_header


def check_counts(shown: str, vertices: int, faces: int) -> None:
    """The mesh budget, for the counts a header declares: ``vertices``, and ``faces`` (each at least
    one triangle; a polygon's triangles are counted again where its corners are read)."""
    for count, limit, name in (
        (vertices, limits.MAX_MESH_VERTICES, "vertices"),
        (faces, limits.MAX_MESH_FACES, "faces"),
    ):
        if count > limit:
            raise SceneError(f"mesh file {shown} declares {count} {name}, over the limit of {limit}")


def check_ply(path: Path, shown: str) -> None:
    """Raise SceneError (without location) where the PLY is not what its header says."""
    with open(path, "rb") as f:
        header = read_header(f, shown)
        check_counts(shown, header.rows("vertex"), header.rows("face"))
        check_body(f, path, header, shown, os.fstat(f.fileno()).st_size)


# trimesh's OFF reader: comments from '#' to the line's end, blank lines dropped, then a keyword
# ending in OFF (COFF, NOFF, ...), the counts and the rows.
_OFF_KEYWORD = re.compile(rb"[A-Z]*OFF")


def check_off(path: Path, shown: str) -> None:
    """Raise SceneError (without location) where the OFF's counts are past the budget or are not
    what its rows hold (trimesh reads fewer faces than declared silently)."""
    size = path.stat().st_size
    with open(path, "rb") as f:
        rows, values, head = 0, 0, []
        for offset, data in pieces(f, 0, size):
            ls = lines(offset, data, shown, comment=b"#")
            kept = np.flatnonzero(ls.words > 0)
            head += [ls.text(int(k)).split(b"#")[0].split() for k in kept[: max(0, 2 - len(head))]]
            rows, values = rows + len(kept), values + int(ls.words[kept].sum())
            if values > limits.MAX_MESH_TEXT_VALUES:
                raise SceneError(
                    f"mesh file {shown} holds more than {limits.MAX_MESH_TEXT_VALUES} values (the limit)"
                )
    words = [w for line in head for w in line][:4]
    if not words or not _OFF_KEYWORD.fullmatch(words[0]):
        raise SceneError(f"mesh file {shown} is not an OFF file (it does not begin with OFF)")
    counts = words[1:3]
    if len(counts) < 2 or not all(c.isdigit() for c in counts):
        raise SceneError(f"mesh file {shown}: its OFF header has no vertex and face counts")
    nv, nf = (int(c) for c in counts)
    check_counts(shown, nv, nf)
    want = (1 if len(head[0]) > 1 else 2) + nv + nf  # the counts on the keyword's line or the next
    if rows != want:
        what = "is truncated: it holds" if rows < want else "is corrupt: it holds"
        raise SceneError(
            f"mesh file {shown} {what} {rows - want + nv + nf} rows, and its OFF header declares "
            f"{nv} vertices and {nf} faces"
        )


def check_obj_cost(path: Path, shown: str) -> None:
    """Raise SceneError (without location) where reading the OBJ would cost more than its size:
    past the mesh budget, limits.MAX_OBJ_PARTS parts or limits.MAX_OBJ_MATERIAL_SWITCHES usemtl."""
    count = ObjCount(shown)
    with open(path, "rb") as f:
        for offset, data in pieces(f, 0, os.fstat(f.fileno()).st_size):
            count.add(lines(offset, data, shown), data)


__all__ = ["check_counts", "check_obj_cost", "check_off", "check_ply"]
