"""What reading an OBJ will cost trimesh 5.2.5 (``trimesh/exchange/obj.py``), counted from its text in
pieces before it is read: vertices (v, vt, vn lines), triangles (a polygon of n corners makes n - 2),
values, ``usemtl`` directives, and the parts they make.

trimesh cuts the text at every ``usemtl``, joins the pieces by material, and makes one part of
each material its faces use. For each part it then scans every vertex of the file (a mask and an
inverse of the whole vertex list), and where the file's library does not name its parts (none, or
one material) every part takes the file's name and trimesh finds a free one by trying name_1,
name_2, ... in turn. Both grow as parts times the file: 20 000 one-face parts took 95 s. ``o`` and
``g`` lines cut nothing (lighthouse reads with trimesh's defaults), so groups cost nothing."""

from __future__ import annotations

import numpy as np

from lighthouse import limits
from lighthouse.errors import SceneError
from lighthouse.scene.mesh_text import Lines, keyword


class ObjCount:
    """Counts over the pieces of one OBJ, each checked against its limit as soon as it passes it
    (so a file far past one stops at the piece that crossed it)."""

    def __init__(self, shown: str) -> None:
        self.shown = shown
        self.vertices = {b"v": 0, b"vt": 0, b"vn": 0}
        self.triangles = self.values = self.switches = 0
        self.material: bytes | None = None  # the usemtl in force (None: before any, a part too)
        self.parts: set[bytes | None] = set()

    def _over(self, what: str, limit: int) -> SceneError:
        return SceneError(f"mesh file {self.shown} has more than {limit} {what} (the limit)")

    def add(self, ls: Lines, data: bytes) -> None:
        """Count one piece (``ls`` its lines, ``data`` its bytes)."""
        self.switches += data.count(b"usemtl ")  # trimesh cuts at each, at a line's start or not
        if self.switches > limits.MAX_OBJ_MATERIAL_SWITCHES:
            raise self._over(
                "usemtl lines, each a cut trimesh makes in its text", limits.MAX_OBJ_MATERIAL_SWITCHES
            )
        data_lines = np.zeros(len(ls.words), dtype=bool)
        for key in self.vertices:
            hit = keyword(ls.heads, key)
            data_lines |= hit
            self.vertices[key] += int(hit.sum())
            if self.vertices[key] > limits.MAX_MESH_VERTICES:
                raise self._over(f"vertices ({key.decode()} lines)", limits.MAX_MESH_VERTICES)
        faces = keyword(ls.heads, b"f")
        self.triangles += int(np.maximum(ls.words[faces] - 3, 0).sum())  # words: f and the corners
        if self.triangles > limits.MAX_MESH_FACES:
            raise self._over("triangles", limits.MAX_MESH_FACES)
        data_lines |= faces
        self.values += int(ls.words[data_lines].sum()) - int(data_lines.sum())
        if self.values > limits.MAX_MESH_TEXT_VALUES:
            raise self._over("values", limits.MAX_MESH_TEXT_VALUES)
        self._parts(ls, faces)

    def _parts(self, ls: Lines, faces: np.ndarray) -> None:
        """The materials that have faces after them, in the piece's order."""
        switch = np.flatnonzero(keyword(ls.heads, b"usemtl"))
        seen = np.concatenate([[0], np.cumsum(faces)])  # seen[k]: face lines before line k
        bounds = np.concatenate([[0], switch, [len(faces)]])
        for k in range(len(bounds) - 1):
            if k:
                self.material = ls.text(int(bounds[k]), skip=len("usemtl"))
            if seen[bounds[k + 1]] > seen[bounds[k]]:
                self.parts.add(self.material)
        if len(self.parts) > limits.MAX_OBJ_PARTS:
            raise self._over(
                "materials with faces (usemtl), each a part trimesh reads apart", limits.MAX_OBJ_PARTS
            )
