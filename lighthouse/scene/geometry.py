"""Triangle meshes as immutable NumPy arrays, and the operations the renderer needs on them."""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property

import numpy as np


def _frozen(a, dtype) -> np.ndarray:
    a = np.ascontiguousarray(a, dtype=dtype)
    a.setflags(write=False)
    return a


@dataclass(frozen=True, eq=False)
class MeshData:
    """Indexed triangles, counter-clockwise seen from outside; ``closed`` if no back face can show."""

    positions: np.ndarray  # (n, 3) float32
    normals: np.ndarray  # (n, 3) float32, unit (or zero where undefined)
    faces: np.ndarray  # (m, 3) uint32
    uvs: np.ndarray | None = None  # (n, 2) float32
    closed: bool = True
    colors: np.ndarray | None = None  # (n, 3) float32 linear RGB: a mesh file's vertex colours
    # (n, 4) float32: a normal map's tangent frame (glTF's TANGENT: xyz along +u, w the handedness,
    # the bitangent w cross(normal, tangent) along +v), the file's or vertex_tangents'
    tangents: np.ndarray | None = None
    uvs2: np.ndarray | None = None  # (n, 2) float32: a second set, which some of a file's maps read

    @property
    def nbytes(self) -> int:
        arrays = (self.positions, self.normals, self.faces, self.uvs, self.colors, self.tangents, self.uvs2)
        return sum(a.nbytes for a in arrays if a is not None)

    @staticmethod
    def build(
        positions, normals, faces, uvs=None, closed=True, colors=None, tangents=None, uvs2=None
    ) -> MeshData:
        return MeshData(
            _frozen(positions, np.float32),
            _frozen(normals, np.float32),
            _frozen(faces, np.uint32),
            None if uvs is None else _frozen(uvs, np.float32),
            closed,
            None if colors is None else _frozen(colors, np.float32),
            None if tangents is None else _frozen(tangents, np.float32),
            None if uvs2 is None else _frozen(uvs2, np.float32),
        )

    @property
    def triangles(self) -> int:
        return len(self.faces)

    @cached_property
    def bounds(self) -> tuple[np.ndarray, np.ndarray]:
        """(lo, hi) of the positions, float64: once a mesh (its arrays are read-only), not once a
        frame for every shadow map fitted to it."""
        return self.positions.min(axis=0).astype(np.float64), self.positions.max(axis=0).astype(np.float64)


def face_normals(positions: np.ndarray, faces: np.ndarray) -> np.ndarray:
    """Unit normal of each face; zero for degenerate (zero-area) faces rather than NaN."""
    p = positions.astype(np.float64)[faces]
    n = np.cross(p[:, 1] - p[:, 0], p[:, 2] - p[:, 0])
    length = np.linalg.norm(n, axis=1, keepdims=True)
    return np.divide(n, length, out=np.zeros_like(n), where=length > 0)


def unweld(mesh: MeshData) -> MeshData:
    """One vertex per face corner, each carrying its face's normal: per-face (flat) precision."""
    f = mesh.faces
    n = np.repeat(face_normals(mesh.positions, f), 3, axis=0)
    uvs = None if mesh.uvs is None else mesh.uvs[f].reshape(-1, 2)
    colors = None if mesh.colors is None else mesh.colors[f].reshape(-1, 3)
    tangents = None if mesh.tangents is None else mesh.tangents[f].reshape(-1, 4)
    uvs2 = None if mesh.uvs2 is None else mesh.uvs2[f].reshape(-1, 2)
    corners = np.arange(f.size).reshape(-1, 3)
    positions = mesh.positions[f].reshape(-1, 3)
    return MeshData.build(positions, n, corners, uvs, mesh.closed, colors, tangents, uvs2)


def normalize_rows(v: np.ndarray) -> np.ndarray:
    length = np.linalg.norm(v, axis=1, keepdims=True)
    return np.divide(v, length, out=np.zeros_like(v, dtype=np.float64), where=length > 0)


def position_groups(positions: np.ndarray) -> np.ndarray:
    """A group id per vertex, shared by every vertex at the same position (to 1e-6 of the mesh's
    size): files split vertices at UV seams and hard edges, and STL at every corner."""
    p = positions.astype(np.float64)
    scale = max(float(np.abs(p).max()), 1e-12)
    keys = np.round(p / scale * 1e6).astype(np.int64)
    return np.unique(keys, axis=0, return_inverse=True)[1].reshape(-1)


def corner_angles(positions: np.ndarray, faces: np.ndarray) -> np.ndarray:
    """(m, 3) interior angle of each face at each of its corners, radians."""
    tri = positions.astype(np.float64)[faces]
    out = np.empty(faces.shape)
    for k in range(3):
        a = normalize_rows(tri[:, (k + 1) % 3] - tri[:, k])
        b = normalize_rows(tri[:, (k + 2) % 3] - tri[:, k])
        out[:, k] = np.arccos(np.clip(np.sum(a * b, axis=1), -1.0, 1.0))
    return out


def is_closed(positions: np.ndarray, faces: np.ndarray) -> bool:
    """Every edge (vertices welded by position) shared by exactly two faces of opposite winding,
    so no back face can show (culling is safe)."""
    g = position_groups(positions)[faces]
    edges = np.concatenate([g[:, [0, 1]], g[:, [1, 2]], g[:, [2, 0]]])
    edges = edges[edges[:, 0] != edges[:, 1]]
    if len(edges) == 0:
        return False
    n = int(g.max()) + 1
    code = edges[:, 0] * n + edges[:, 1]
    if len(np.unique(code)) != len(code):
        return False
    return bool(np.all(np.isin(edges[:, 1] * n + edges[:, 0], code)))


def creased_normals(mesh: MeshData, angle: float, keep_valid: bool = False) -> MeshData:
    """Normals smooth within ``angle`` degrees, hard beyond it (three.js toCreasedNormals, Blender's
    auto smooth): each face corner averages, weighted by their corner angles, the normals of the
    faces around its position that differ from its own face's by at most ``angle``; corners with
    equal (vertex, normal) are welded again. 0 gives flat faces, 180 smooths everything.

    ``keep_valid``: the mesh's own normal stays wherever it is usable (non-zero, on the side its
    face faces), so a file's few broken normals are mended without touching the rest."""
    f = mesh.faces.astype(np.int64)
    unit = face_normals(mesh.positions, f)
    corners = f.reshape(-1)  # corner c belongs to face c // 3
    group = position_groups(mesh.positions)[corners]
    weight = corner_angles(mesh.positions, f).reshape(-1)
    # Every pair of corners at one position: a vertex has a handful of faces, so few pairs.
    order = np.argsort(group, kind="stable")
    sizes = np.bincount(group)
    starts = np.concatenate([[0], np.cumsum(sizes)[:-1]])
    per = sizes[group[order]]
    a = np.repeat(order, per)
    offset = np.arange(len(a)) - np.repeat(np.cumsum(per) - per, per)
    b = order[starts[group[a]] + offset]
    na, nb = unit[a // 3], unit[b // 3]
    near = np.sum(na * nb, axis=1) >= np.cos(np.radians(angle)) - 1e-9
    w = nb[near] * weight[b[near]][:, None]
    sums = np.column_stack([np.bincount(a[near], w[:, k], minlength=len(corners)) for k in range(3)])
    normals = normalize_rows(sums)
    if keep_valid:
        own = mesh.normals.astype(np.float64)[corners]
        facing = np.sum(own * unit[np.arange(len(corners)) // 3], axis=1) > 0
        usable = (np.linalg.norm(own, axis=1) > 0.5) & facing
        normals = np.where(usable[:, None], normalize_rows(own), normals)
    # Weld corners back where vertex and normal agree, so a smooth surface stays shared.
    keys = np.column_stack([corners, np.round(normals * 1e6).astype(np.int64)])
    _, first, inverse = np.unique(keys, axis=0, return_index=True, return_inverse=True)
    src = corners[first]
    return MeshData.build(
        mesh.positions[src],
        normals[first],
        inverse.reshape(-1, 3),
        None if mesh.uvs is None else mesh.uvs[src],
        mesh.closed,
        None if mesh.colors is None else mesh.colors[src],
        None if mesh.tangents is None else mesh.tangents[src],
        None if mesh.uvs2 is None else mesh.uvs2[src],
    )


def hull_normals(mesh: MeshData) -> np.ndarray:
    """Per-vertex normals averaged over every vertex at the same position, each face weighted by
    its angle at the corner (so a cube corner gets (1, 1, 1)/sqrt(3) however its faces are split
    into triangles). A hull pushed out along them stays closed at hard creases, where the shading
    normals of coincident vertices differ (a flat-shaded cube)."""
    group = position_groups(mesh.positions)
    unit = face_normals(mesh.positions, mesh.faces)
    angle = corner_angles(mesh.positions, mesh.faces)
    sums = np.zeros((group.max() + 1, 3))
    for k in range(3):
        np.add.at(sums, group[mesh.faces[:, k]], unit * angle[:, k][:, None])
    return normalize_rows(sums[group]).astype(np.float32)


def morton_codes(points: np.ndarray, bits: int = 10) -> np.ndarray:
    """Z-order (Morton) codes of points in their bounding box, ``bits`` a coordinate."""
    lo, hi = points.min(axis=0), points.max(axis=0)
    q = ((points - lo) / np.maximum(hi - lo, 1e-12) * (2**bits - 1)).astype(np.uint64)
    code = np.zeros(len(points), np.uint64)
    for b in range(bits):
        for axis in range(3):
            code |= ((q[:, axis] >> np.uint64(b)) & np.uint64(1)) << np.uint64(3 * b + axis)
    return code


def in_locality_order(mesh: MeshData) -> MeshData:
    """The same triangles drawn in an order the GPU's caches like: faces along a Z-order curve of
    their centroids, vertices renumbered by first use, so that neighbouring triangles share recent
    vertices and nearby memory (issue #12). A subdivided icosahedron appends each level's midpoints
    at the end, so a face's three vertices lie far apart: its average cache miss ratio was 3.0 (every
    vertex a miss, for a 32-entry FIFO) and 0.73 after; drawn 1.5x faster on llvmpipe (measured at
    81 920 triangles, 512x512: 39 ms to 26), the same image to the bit."""
    faces = mesh.faces[np.argsort(morton_codes(mesh.positions[mesh.faces].mean(axis=1)), kind="stable")]
    used, first = np.unique(faces.reshape(-1), return_index=True)
    order = used[np.argsort(first)]  # old vertex ids in the order of first use
    remap = np.empty(len(mesh.positions), np.int64)
    remap[order] = np.arange(len(order))
    pick = lambda a: None if a is None else a[order]  # noqa: E731
    return MeshData.build(
        mesh.positions[order],
        mesh.normals[order],
        remap[faces],
        pick(mesh.uvs),
        mesh.closed,
        pick(mesh.colors),
        pick(mesh.tangents),
        pick(mesh.uvs2),
    )
