"""Primitive meshes generated in NumPy (so a scene of primitives never imports trimesh).

Each takes a ``detail`` (its tessellation) and returns a MeshData in the object space of
docs/conventions.md: sphere and icosphere of radius 1, cube [-1, 1]^3, plane x, z in [-1, 1] at y = 0.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from lighthouse.scene.geometry import MeshData, in_locality_order, normalize_rows


def _grid_faces(rows: int, cols: int) -> np.ndarray:
    """Two CCW triangles per cell of a (rows+1) x (cols+1) vertex grid, row-major."""
    i, j = np.meshgrid(np.arange(rows), np.arange(cols), indexing="ij")
    a = (i * (cols + 1) + j).ravel()
    b, c, d = a + 1, a + cols + 1, a + cols + 2
    return np.concatenate([np.stack([a, c, b], 1), np.stack([b, c, d], 1)])


def sphere(detail: int) -> MeshData:
    """UV sphere: ``detail`` latitude bands, twice as many longitudes (about 4 detail^2 triangles)."""
    stacks, segments = max(detail, 2), 2 * max(detail, 2)
    theta = np.linspace(0, np.pi, stacks + 1)[:, None]  # from +Y down
    phi = np.linspace(0, 2 * np.pi, segments + 1)[None, :]
    p = np.stack(
        np.broadcast_arrays(np.sin(theta) * np.sin(phi), np.cos(theta), np.sin(theta) * np.cos(phi)), -1
    )
    p = p.reshape(-1, 3)
    uv = np.stack(np.broadcast_arrays(phi / (2 * np.pi), 1 - theta / np.pi), -1).reshape(-1, 2)
    faces = _grid_faces(stacks, segments)
    # Drop the triangles that collapse to a point at the poles.
    pa, pb, pc = (p[faces[:, k]] for k in range(3))
    keep = np.linalg.norm(np.cross(pb - pa, pc - pa), axis=1) > 1e-12
    return MeshData.build(p, p, faces[keep], uv)


_ICO_T = (1 + 5**0.5) / 2
_ICO_V = np.array(
    [
        [-1, _ICO_T, 0],
        [1, _ICO_T, 0],
        [-1, -_ICO_T, 0],
        [1, -_ICO_T, 0],
        [0, -1, _ICO_T],
        [0, 1, _ICO_T],
        [0, -1, -_ICO_T],
        [0, 1, -_ICO_T],
        [_ICO_T, 0, -1],
        [_ICO_T, 0, 1],
        [-_ICO_T, 0, -1],
        [-_ICO_T, 0, 1],
    ],
    dtype=np.float64,
)
_ICO_F = np.array(
    [
        [0, 11, 5],
        [0, 5, 1],
        [0, 1, 7],
        [0, 7, 10],
        [0, 10, 11],
        [1, 5, 9],
        [5, 11, 4],
        [11, 10, 2],
        [10, 7, 6],
        [7, 1, 8],
        [3, 9, 4],
        [3, 4, 2],
        [3, 2, 6],
        [3, 6, 8],
        [3, 8, 9],
        [4, 9, 5],
        [2, 4, 11],
        [6, 2, 10],
        [8, 6, 7],
        [9, 8, 1],
    ]
)


def icosphere(detail: int) -> MeshData:
    """Subdivided icosahedron: 20 * 4^detail triangles, every vertex on the unit sphere."""
    v, f = normalize_rows(_ICO_V), _ICO_F
    for _ in range(detail):
        edges = np.sort(np.concatenate([f[:, [0, 1]], f[:, [1, 2]], f[:, [2, 0]]]), axis=1)
        unique, inverse = np.unique(edges, axis=0, return_inverse=True)
        mid = normalize_rows(v[unique[:, 0]] + v[unique[:, 1]])
        m = inverse.reshape(3, -1).T + len(v)  # midpoints of edges 01, 12, 20 of each face
        v = np.concatenate([v, mid])
        a, b, c = f.T
        f = np.concatenate(
            [
                np.stack([a, m[:, 0], m[:, 2]], 1),
                np.stack([b, m[:, 1], m[:, 0]], 1),
                np.stack([c, m[:, 2], m[:, 1]], 1),
                m,
            ]
        )
    uv = np.stack(
        [0.5 + np.arctan2(v[:, 0], v[:, 2]) / (2 * np.pi), 0.5 + np.arcsin(np.clip(v[:, 1], -1, 1)) / np.pi],
        1,
    )
    return in_locality_order(MeshData.build(v, v, f, uv))


def plane(detail: int) -> MeshData:
    """The square x, z in [-1, 1] at y = 0 facing +Y, ``detail`` cells a side; open (two-sided)."""
    n = max(detail, 1)
    s = np.linspace(-1, 1, n + 1)
    z, x = np.meshgrid(s, s, indexing="ij")  # rows run along -z so that faces wind CCW seen from +Y
    p = np.stack([x, np.zeros_like(x), -z], -1).reshape(-1, 3)
    uv = np.stack([(p[:, 0] + 1) / 2, (p[:, 2] + 1) / 2 * -1 + 1], 1)
    normals = np.tile([0.0, 1.0, 0.0], (len(p), 1))
    return MeshData.build(p, normals, _grid_faces(n, n)[:, [0, 2, 1]], uv, closed=False)


def cube(detail: int) -> MeshData:
    """[-1, 1]^3 with hard edges: each face its own vertices and normal."""
    base = plane(detail)
    rotations = [
        np.eye(3),
        np.diag([1.0, -1.0, -1.0]),  # +Y, -Y
        np.array([[1, 0, 0], [0, 0, -1], [0, 1, 0.0]]),
        np.array([[1, 0, 0], [0, 0, 1], [0, -1, 0.0]]),
        np.array([[0, 1, 0], [-1, 0, 0], [0, 0, 1.0]]),
        np.array([[0, -1, 0], [1, 0, 0], [0, 0, 1.0]]),
    ]
    ps, ns, fs, uvs = [], [], [], []
    for k, r in enumerate(rotations):
        ps.append((base.positions + [0, 1, 0]) @ r.T)
        ns.append(base.normals @ r.T)
        fs.append(base.faces + k * len(base.positions))
        uvs.append(base.uvs)
    return MeshData.build(np.concatenate(ps), np.concatenate(ns), np.concatenate(fs), np.concatenate(uvs))


def _revolve(profile: np.ndarray, normals: np.ndarray, segments: int, v: np.ndarray) -> MeshData:
    """Revolve a (k, 2) profile of (radius, y) about +Y; ``normals`` are (k, 2) of (radial, y)."""
    phi = np.linspace(0, 2 * np.pi, segments + 1)[None, :]
    r, y = profile[:, :1], profile[:, 1:]
    p = np.stack(np.broadcast_arrays(r * np.sin(phi), y, r * np.cos(phi)), -1).reshape(-1, 3)
    nr, ny = normals[:, :1], normals[:, 1:]
    n = np.stack(np.broadcast_arrays(nr * np.sin(phi), ny, nr * np.cos(phi)), -1).reshape(-1, 3)
    uv = np.stack(np.broadcast_arrays(phi / (2 * np.pi), v[:, None]), -1).reshape(-1, 2)
    faces = _grid_faces(len(profile) - 1, segments)
    pa, pb, pc = (p[faces[:, k]] for k in range(3))
    keep = np.linalg.norm(np.cross(pb - pa, pc - pa), axis=1) > 1e-12
    return MeshData.build(p, normalize_rows(n), faces[keep], uv)


def torus(detail: int) -> MeshData:
    """Ring of major radius 1 and tube radius 0.35 about +Y; 8 detail^2 triangles."""
    d = max(detail, 2)
    a = np.linspace(0, 2 * np.pi, 2 * d + 1)  # around the tube, starting outside, going up
    normal = np.stack([np.cos(a), np.sin(a)], 1)
    return _revolve(
        np.stack([1 + 0.35 * np.cos(a), 0.35 * np.sin(a)], 1)[::-1],
        normal[::-1],
        4 * d,
        a[::-1] / (2 * np.pi),
    )


def _capped(radii: tuple[float, float], segments: int) -> MeshData:
    """A frustum from radius r0 at y = -1 to r1 at y = 1, with flat caps: cylinder and cone."""
    r0, r1 = radii
    side = np.array([2.0, r0 - r1]) / np.hypot(2.0, r0 - r1)  # outward normal of the slanted side
    profile = np.array([[0, 1], [r1, 1], [r1, 1], [r0, -1], [r0, -1], [0, -1.0]])
    normals = np.array([[0, 1], [0, 1], side, side, [0, -1], [0, -1.0]])
    return _revolve(profile, normals, segments, np.array([1, 0.9, 0.9, 0.1, 0.1, 0.0]))


def cylinder(detail: int) -> MeshData:
    """Radius 1, y in [-1, 1], capped; 4 detail segments around."""
    return _capped((1.0, 1.0), 4 * max(detail, 1))


def cone(detail: int) -> MeshData:
    """Base radius 1 at y = -1, apex at y = 1, capped; 4 detail segments around."""
    return _capped((1.0, 1e-9), 4 * max(detail, 1))


@dataclass(frozen=True)
class Primitive:
    make: Callable[[int], MeshData]
    default_detail: int
    max_detail: int
    detail_means: str


PRIMITIVES: dict[str, Primitive] = {
    "sphere": Primitive(sphere, 24, 512, "latitude bands (2x as many longitudes), ~4 d^2 triangles"),
    "icosphere": Primitive(icosphere, 4, 8, "subdivisions of an icosahedron, 20 * 4^d triangles"),
    "cube": Primitive(cube, 1, 256, "cells per edge of each face"),
    "plane": Primitive(plane, 1, 512, "cells per side"),
    "torus": Primitive(torus, 12, 256, "tube segments / 2 (4 d around the ring)"),
    "cylinder": Primitive(cylinder, 8, 512, "segments / 4 around"),
    "cone": Primitive(cone, 8, 512, "segments / 4 around"),
}
