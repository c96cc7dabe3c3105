"""Triangle meshes as immutable NumPy arrays, and the operations the renderer needs on them."""

from __future__ import annotations

from dataclasses import dataclass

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

    @staticmethod
    def build(positions, normals, faces, uvs=None, closed=True) -> MeshData:
        return MeshData(
            _frozen(positions, np.float32),
            _frozen(normals, np.float32),
            _frozen(faces, np.uint32),
            None if uvs is None else _frozen(uvs, np.float32),
            closed,
        )

    @property
    def triangles(self) -> int:
        return len(self.faces)

    def bounds(self) -> tuple[np.ndarray, np.ndarray]:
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
    return MeshData.build(
        mesh.positions[f].reshape(-1, 3), n, np.arange(f.size).reshape(-1, 3), uvs, mesh.closed
    )


def normalize_rows(v: np.ndarray) -> np.ndarray:
    length = np.linalg.norm(v, axis=1, keepdims=True)
    return np.divide(v, length, out=np.zeros_like(v, dtype=np.float64), where=length > 0)


def hull_normals(mesh: MeshData) -> np.ndarray:
    """Per-vertex normals averaged over every vertex at the same position, each face weighted by
    its angle at the corner (so a cube corner gets (1, 1, 1)/sqrt(3) however its faces are split
    into triangles). A hull pushed out along them stays closed at hard creases, where the shading
    normals of coincident vertices differ (a flat-shaded cube)."""
    p = mesh.positions.astype(np.float64)
    scale = max(float(np.abs(p).max()), 1e-12)
    keys = np.round(p / scale * 1e6).astype(np.int64)  # coincident to 1e-6 of the mesh's size
    _, group = np.unique(keys, axis=0, return_inverse=True)
    group = group.reshape(-1)
    tri = p[mesh.faces]
    unit = face_normals(mesh.positions, mesh.faces)
    sums = np.zeros((group.max() + 1, 3))
    for k in range(3):
        a = normalize_rows(tri[:, (k + 1) % 3] - tri[:, k])
        b = normalize_rows(tri[:, (k + 2) % 3] - tri[:, k])
        angle = np.arccos(np.clip(np.sum(a * b, axis=1), -1.0, 1.0))
        np.add.at(sums, group[mesh.faces[:, k]], unit * angle[:, None])
    return normalize_rows(sums[group]).astype(np.float32)
