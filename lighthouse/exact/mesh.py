"""Exact ray casting of triangle meshes for the reference (exact/rays.py): a mesh file's triangles
are the surface, so the exact answer is the ray's nearest triangle (Moller-Trumbore), with the
vertex attributes (normals, colours) interpolated by the hit's barycentric coordinates: what
perspective-correct interpolation gives, without a rasteriser.

Imports only NumPy; shares no code with the renderer.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

RAY_TRIANGLE_BUDGET = 1 << 21  # rays x triangles tested at once (memory: about 24 bytes each, x 6)
EDGE_EPS = 1e-12  # a ray through a shared edge hits one of its triangles, never neither


@dataclass(frozen=True, eq=False)
class RefMesh:
    positions: np.ndarray  # (n, 3) object space
    faces: np.ndarray  # (m, 3) vertex indices
    normals: np.ndarray | None = None  # (n, 3); None: each face's own (flat) normal
    colors: np.ndarray | None = None  # (n, 3) linear RGB, multiplying the material colour
    uvs: np.ndarray | None = None  # (n, 2) texture coordinates, v up (an albedo map's)
    tangents: np.ndarray | None = None  # (n, 4) a normal map's frame: xyz along +u, w the handedness
    uvs2: np.ndarray | None = None  # (n, 2) a second set, which some of a file's maps read


def nearest_hits(mesh: RefMesh, o: np.ndarray, d: np.ndarray) -> tuple[np.ndarray, ...]:
    """(t, face, u, v) of each ray's nearest triangle in front of its origin (t > 0 in ray units),
    t = nan and face = -1 where it hits none. Rays (N, 3) in the mesh's object space."""
    p = np.asarray(mesh.positions, dtype=np.float64)[np.asarray(mesh.faces, dtype=np.int64)]
    v0, e1, e2 = p[:, 0], p[:, 1] - p[:, 0], p[:, 2] - p[:, 0]
    n = len(o)
    best_t = np.full(n, np.inf)
    best_f = np.full(n, -1, dtype=np.int64)
    best_u, best_v = np.zeros(n), np.zeros(n)
    step = max(1, RAY_TRIANGLE_BUDGET // max(n, 1))
    for start in range(0, len(p), step):
        sl = slice(start, start + step)
        pvec = np.cross(d[:, None, :], e2[None, sl])
        det = np.sum(e1[None, sl] * pvec, axis=-1)
        ok = np.abs(det) > 1e-300
        inv = np.divide(1.0, det, out=np.zeros_like(det), where=ok)
        tvec = o[:, None, :] - v0[None, sl]
        u = np.sum(tvec * pvec, axis=-1) * inv
        qvec = np.cross(tvec, e1[None, sl])
        v = np.sum(d[:, None, :] * qvec, axis=-1) * inv
        t = np.sum(e2[None, sl] * qvec, axis=-1) * inv
        hit = ok & (u >= -EDGE_EPS) & (v >= -EDGE_EPS) & (u + v <= 1 + EDGE_EPS) & (t > 0)
        t = np.where(hit, t, np.inf)
        k = np.argmin(t, axis=1)
        rows = np.arange(n)
        closer = t[rows, k] < best_t
        best_t[closer] = t[rows, k][closer]
        best_f[closer] = start + k[closer]
        best_u[closer], best_v[closer] = u[rows, k][closer], v[rows, k][closer]
    best_t[best_f < 0] = np.nan
    return best_t, best_f, best_u, best_v


def surface(mesh: RefMesh, o: np.ndarray, d: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray | None]:
    """At each ray's nearest hit (every ray must hit): the object-space shading normal (not unit),
    whether the triangle is seen from its back (clockwise on screen), and the vertex colour; the
    texture coordinates there are ``uv_at``'s."""
    _, f, u, v = nearest_hits(mesh, o, d)
    faces = np.asarray(mesh.faces, dtype=np.int64)[f]
    w = np.stack([1.0 - u - v, u, v], axis=1)[:, :, None]  # barycentric weights of the 3 corners
    p = np.asarray(mesh.positions, dtype=np.float64)[faces]
    geometric = np.cross(p[:, 1] - p[:, 0], p[:, 2] - p[:, 0])
    back = np.sum(geometric * d, axis=1) > 0.0
    if mesh.normals is None:
        normal = geometric
    else:
        normal = np.sum(np.asarray(mesh.normals, dtype=np.float64)[faces] * w, axis=1)
    colors = None
    if mesh.colors is not None:
        colors = np.sum(np.asarray(mesh.colors, dtype=np.float64)[faces] * w, axis=1)
    return normal, back, colors


def uv_at(mesh: RefMesh, o: np.ndarray, d: np.ndarray, second: bool = False) -> np.ndarray:
    """(N, 2) texture coordinates at each ray's nearest hit: the corners' by barycentric weights
    (``second``: of the second set, ``uvs2``)."""
    _, f, u, v = nearest_hits(mesh, o, d)
    faces = np.asarray(mesh.faces, dtype=np.int64)[f]
    w = np.stack([1.0 - u - v, u, v], axis=1)[:, :, None]
    uvs = mesh.uvs2 if second else mesh.uvs
    return np.sum(np.asarray(uvs, dtype=np.float64)[faces] * w, axis=1)


def tangent_at(mesh: RefMesh, o: np.ndarray, d: np.ndarray) -> np.ndarray:
    """(N, 4) the tangent at each ray's nearest hit: the corners' xyz by barycentric weights (not
    unit), and w their weighted handedness (its sign is the frame's)."""
    _, f, u, v = nearest_hits(mesh, o, d)
    faces = np.asarray(mesh.faces, dtype=np.int64)[f]
    w = np.stack([1.0 - u - v, u, v], axis=1)[:, :, None]
    return np.sum(np.asarray(mesh.tangents, dtype=np.float64)[faces] * w, axis=1)
