"""Tangent frames for a normal map where the file gives none (glTF 3.7.2.1: "client implementations
SHOULD calculate tangents using default MikkTSpace algorithms").

No maintained MikkTSpace binding installs from PyPI here, so this is the per-vertex method that
MikkTSpace refines (Lengyel, "Computing Tangent Space Basis Vectors for an Arbitrary Mesh", 2001),
with two of MikkTSpace's rules: each face's tangent is weighted by the corner's angle, and a vertex
shared by faces of opposite handedness (a mirrored UV seam) is split, one copy per handedness, so
neither side's tangent cancels the other's. Where the texture coordinates are affine over a smooth
surface (a plane, a cylinder's side, a sphere away from its poles) every such method gives the
surface's dP/du exactly: tests/scene/test_tangents.py measures it against the analytic tangent.
"""

from __future__ import annotations

import numpy as np

from lighthouse.scene.geometry import MeshData, corner_angles, face_normals, normalize_rows


def _any_perpendicular(n: np.ndarray) -> np.ndarray:
    """A unit vector perpendicular to each unit row of ``n`` (for vertices no face gave a tangent)."""
    axis = np.where(np.abs(n[:, :1]) < 0.9, [[1.0, 0.0, 0.0]], [[0.0, 1.0, 0.0]])
    return normalize_rows(np.cross(n, axis))


def face_tangents(positions: np.ndarray, faces: np.ndarray, uvs: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(dP/du, dP/dv) of each face, float64 (zero where its texture coordinates have no area)."""
    p = positions.astype(np.float64)[faces]
    t = uvs.astype(np.float64)[faces]
    e1, e2 = p[:, 1] - p[:, 0], p[:, 2] - p[:, 0]
    d1, d2 = t[:, 1] - t[:, 0], t[:, 2] - t[:, 0]
    det = d1[:, 0] * d2[:, 1] - d2[:, 0] * d1[:, 1]
    ok = np.abs(det) > 1e-20
    r = np.divide(1.0, det, out=np.zeros_like(det), where=ok)[:, None]
    du = (e1 * d2[:, 1:2] - e2 * d1[:, 1:2]) * r
    dv = (e2 * d1[:, 0:1] - e1 * d2[:, 0:1]) * r
    return du, dv


def vertex_tangents(mesh: MeshData) -> MeshData:
    """``mesh`` with a tangent per vertex, (x, y, z, w): xyz the angle-weighted average of its faces'
    dP/du made perpendicular to the vertex normal, w = +1 or -1 as dP/dv lies along
    cross(normal, tangent) or against it; vertices split where the handedness changes. Needs uvs."""
    faces = mesh.faces.astype(np.int64)
    du, dv = face_tangents(mesh.positions, faces, mesh.uvs)
    unit = face_normals(mesh.positions, faces)
    hand = np.where(np.sum(np.cross(unit, du) * dv, axis=1) < 0.0, -1, 1)  # per face
    # One vertex per (vertex, handedness) among the faces that use it.
    corners = np.column_stack([faces.reshape(-1), np.repeat(hand, 3)])
    keys, inverse = np.unique(corners, axis=0, return_inverse=True)
    inverse = inverse.reshape(-1)
    src = keys[:, 0]
    n = normalize_rows(mesh.normals.astype(np.float64)[src])
    weight = corner_angles(mesh.positions, faces).reshape(-1)
    per_corner = np.repeat(normalize_rows(du), 3, axis=0) * weight[:, None]
    sums = np.column_stack([np.bincount(inverse, per_corner[:, k], minlength=len(src)) for k in range(3)])
    t = sums - n * np.sum(sums * n, axis=1, keepdims=True)  # Gram-Schmidt against the normal
    length = np.linalg.norm(t, axis=1)
    t = np.where((length > 1e-12)[:, None], t / np.maximum(length, 1e-300)[:, None], _any_perpendicular(n))
    tangents = np.column_stack([t, keys[:, 1].astype(np.float64)])
    pick = lambda a: None if a is None else a[src]  # noqa: E731
    return MeshData.build(
        mesh.positions[src],
        mesh.normals[src],
        inverse.reshape(-1, 3),
        mesh.uvs[src],
        mesh.closed,
        pick(mesh.colors),
        tangents,
        pick(mesh.uvs2),
    )
