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
