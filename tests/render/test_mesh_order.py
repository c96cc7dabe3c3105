"""Triangles in an order the GPU's caches like (lighthouse/scene/geometry.in_locality_order, issue
#12): the same triangles, a far lower cache miss ratio, and the same image to the bit."""

from __future__ import annotations

from collections import deque
from dataclasses import replace

import numpy as np

from lighthouse.scene import resolve, scene_from_text
from lighthouse.scene.geometry import MeshData, in_locality_order
from lighthouse.scene.primitives import icosphere


def miss_ratio(faces: np.ndarray, cache: int = 32) -> float:
    """Average cache misses a triangle for a FIFO post-transform cache of ``cache`` vertices."""
    fifo, held, misses = deque(), set(), 0
    for v in faces.reshape(-1).tolist():
        if v not in held:
            misses += 1
            fifo.append(v)
            held.add(v)
            if len(fifo) > cache:
                held.discard(fifo.popleft())
    return misses / len(faces)


def triangles(mesh: MeshData) -> set:
    """Each triangle as its three corners' positions, rotated to start at its least (order kept)."""
    out = set()
    for tri in mesh.positions[mesh.faces].round(6):
        corners = [tuple(c) for c in tri]
        k = corners.index(min(corners))
        out.add(tuple(corners[k:] + corners[:k]))
    return out


def scrambled(mesh: MeshData, seed: int = 3) -> MeshData:
    rng = np.random.default_rng(seed)
    perm = rng.permutation(len(mesh.positions))
    inverse = np.argsort(perm)
    faces = inverse[mesh.faces][rng.permutation(len(mesh.faces))]
    return MeshData.build(mesh.positions[perm], mesh.normals[perm], faces, mesh.uvs[perm], mesh.closed)


def test_the_icosphere_is_drawn_in_locality_order():
    ico = icosphere(4)
    assert miss_ratio(ico.faces) < 1.0  # measured 0.73 at detail 6 (3.0, every vertex missed, before)
    bad = scrambled(ico)
    assert miss_ratio(bad.faces) > 2.5
    good = in_locality_order(bad)
    assert miss_ratio(good.faces) < 1.0
    assert triangles(good) == triangles(bad) and len(good.faces) == len(bad.faces)
    assert len(good.positions) == len(bad.positions)


def test_the_order_changes_no_pixel(session):
    base = resolve(scene_from_text("objects: [{mesh: icosphere, detail: 3}]\nrender: {size: [128, 128]}\n"))
    node = base.nodes[0]
    other = replace(base, nodes=(replace(node, mesh=scrambled(node.mesh)),))
    assert np.array_equal(session.render(base), session.render(other))
