"""A glTF's node forest: each node at most one parent and no cycle, its matrix, translation,
rotation and scale, and each node with a mesh placed where float32 can draw it, within the depth
trimesh can compose and the parts lighthouse draws; then the scenes' roots."""

from __future__ import annotations

import itertools

import numpy as np

from lighthouse import limits
from lighthouse.scene.gltf_fields import F32, Doc


def _rotations(q: np.ndarray) -> np.ndarray:
    """(N, 3, 3) rotations of (N, 4) quaternions (x, y, z, w), normalised as trimesh does; a zero
    one, as in trimesh, is no rotation."""
    length = np.sqrt(np.einsum("ij,ij->i", q, q))[:, None]
    q = np.where(length > 1e-6, q / np.where(length > 0, length, 1), (0.0, 0.0, 0.0, 1.0))
    x, y, z, w = q.T
    return np.stack(
        [
            [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
            [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
            [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)],
        ]
    ).transpose(2, 0, 1)


def _locals(d: Doc, nodes: list[dict]) -> np.ndarray:
    """Each node's matrix as trimesh composes it, matrix @ T @ R @ S, its numbers checked first."""
    n = len(nodes)
    m, t = np.tile(np.eye(4), (n, 1, 1)), np.zeros((n, 3))
    q, s = np.tile((0.0, 0.0, 0.0, 1.0), (n, 1)), np.ones((n, 3))
    for i, node in enumerate(nodes):
        at = f"nodes[{i}]"
        if (matrix := d.numbers(node, "matrix", at, 16)) is not None:
            m[i] = np.reshape(matrix, (4, 4)).T  # written column by column
            if np.abs(m[i, 3] - (0, 0, 0, 1)).max() > 1e-6:  # a projection would divide points by w
                row = ", ".join(f"{v:g}" for v in m[i, 3])
                raise d.error(
                    f"{at}.matrix", f"its last row is {row}, not 0, 0, 0, 1: a node's matrix is affine"
                )
        for key, into, lo in (("translation", t, -F32), ("rotation", q, -1), ("scale", s, -F32)):
            if (value := d.numbers(node, key, at, into.shape[1], lo, -lo)) is not None:
                into[i] = value
    trs = np.zeros((n, 4, 4))
    trs[:, :3, :3] = _rotations(q) * s[:, None, :]
    trs[:, :3, 3], trs[:, 3, 3] = t, 1
    with np.errstate(all="ignore"):  # overflow is what check_nodes looks for
        return m @ trs


def _depths(d: Doc, parent: list[int]) -> list[int]:
    """Each node's depth below its root (0), walking up each chain once (a chain may be 100 000
    long); a node that is its own ancestor is an error (trimesh would walk the cycle's edges)."""
    depth = [-1] * len(parent)  # -1: not yet seen, -2: on the chain being walked
    for i in range(len(parent)):
        chain, j = [], i
        while j >= 0 and depth[j] == -1:
            depth[j] = -2
            chain.append(j)
            j = parent[j]
        if j >= 0 and depth[j] == -2:
            raise d.error(
                f"nodes[{j}].children", f"they lead back to nodes[{j}]: a node cannot be its own ancestor"
            )
        level = depth[j] if j >= 0 else -1
        for k in reversed(chain):
            level += 1
            depth[k] = level
    return depth


def _worlds(local: np.ndarray, parent: list[int], depth: list[int]) -> np.ndarray:
    """Every node's matrix through its parents, a level of the forest at a time (a level of one
    node, as along a chain, without NumPy's fancy indexing)."""
    world = local.copy()
    order = np.argsort(depth, kind="stable")
    cuts = [0, *(np.flatnonzero(np.diff(np.asarray(depth)[order])) + 1).tolist(), len(order)]
    up = np.asarray(parent)
    with np.errstate(all="ignore"):  # overflow is what the caller looks for
        for start, end in itertools.pairwise(cuts[1:]):  # the first level, the roots, is as it is
            if end - start == 1:
                i = int(order[start])
                world[i] = world[parent[i]] @ local[i]
            else:
                group = order[start:end]
                world[group] = world[up[group]] @ local[group]
    return world


def _drawn(d: Doc, nodes: list[dict], depth: list[int], primitives: list[int]) -> list[int]:
    """The nodes with a mesh, each within the depth trimesh can compose (it multiplies each node's
    path with numpy's multi_dot, whose ordering is cubic in the path: a chain of 100 took 3 s and of
    200 61 s) and all together within the parts lighthouse draws."""
    drawn = [i for i, node in enumerate(nodes) if "mesh" in node]
    deepest = max(drawn, key=lambda i: depth[i], default=None)
    if deepest is not None and depth[deepest] + 1 > limits.MAX_GLTF_NODE_DEPTH:
        raise d.error(
            f"nodes[{deepest}]",
            f"its mesh is {depth[deepest] + 1} nodes deep, over the limit of {limits.MAX_GLTF_NODE_DEPTH}",
        )
    parts = sum(primitives[nodes[i]["mesh"]] for i in drawn)
    if parts > limits.MAX_GLTF_PARTS:
        raise d.error(
            "nodes",
            f"their meshes make {parts} parts (each primitive of each node), over the limit of "
            f"{limits.MAX_GLTF_PARTS}",
        )
    return drawn


def check_nodes(d: Doc, primitives: list[int]) -> list[int]:
    """Each node's fields, one parent at most and no cycle; every node with a mesh placed where
    float32 can draw it and invert its normal matrix, as the scene's own objects must be (their
    axes, the matrix's singular values, from limits.MIN_WORLD_AXIS to float32's largest). Returns
    each node's parent (-1 for a root)."""
    nodes = d.items("nodes")
    parent = [-1] * len(nodes)
    for i, node in enumerate(nodes):
        at = f"nodes[{i}]"
        for k in d.indices(node, "children", at, "nodes"):
            if parent[k] >= 0:
                raise d.error(
                    f"{at}.children",
                    f"nodes[{k}] is a child of nodes[{parent[k]}] already: a node has one parent",
                )
            parent[k] = i
        for key, target in (("mesh", "meshes"), ("camera", "cameras"), ("skin", "skins")):
            d.index(node, key, at, target)
    local = _locals(d, nodes)
    depth = _depths(d, parent)
    drawn = _drawn(d, nodes, depth, primitives)
    if not drawn:
        return parent
    world = _worlds(local, parent, depth)
    with np.errstate(all="ignore"):
        finite = np.all(np.abs(world) <= F32, axis=(1, 2))  # NaN fails too
        axes = np.zeros((len(nodes), 3))
        axes[finite] = np.linalg.svd(world[finite, :3, :3], compute_uv=False)
    bad = ~finite | (axes[:, 2] < limits.MIN_WORLD_AXIS)
    for i in (i for i in drawn if bad[i]):
        while parent[i] >= 0 and bad[parent[i]]:  # name the first node of the chain that went wrong
            i = parent[i]
        key = next((k for k in ("matrix", "scale", "translation") if k in nodes[i]), None)
        through = " through its parents" if parent[i] >= 0 else ""
        scaled = f" (its axes scaled by {axes[i, 2]:.3g})" if finite[i] else ""
        raise d.error(
            f"nodes[{i}].{key}" if key else f"nodes[{i}]",
            f"its world matrix{through} is beyond float32{scaled}: it cannot be drawn or inverted",
        )
    return parent


def check_scenes(d: Doc, parent: list[int]) -> None:
    if "scenes" in d.doc and not d.items("scenes"):  # trimesh reads the first: an IndexError
        raise d.error("scenes", "an empty list: glTF 2.0 wants at least one where the key is written")
    for i, s in enumerate(d.items("scenes")):
        for k, n in enumerate(d.indices(s, "nodes", f"scenes[{i}]", "nodes")):
            if parent[n] >= 0:
                raise d.error(
                    f"scenes[{i}].nodes[{k}]", f"nodes[{n}] is a child of nodes[{parent[n]}], not a root"
                )
    d.index(d.doc, "scene", "", "scenes")


def world_matrices(doc: dict, shown: str) -> np.ndarray:
    """(nodes, 4, 4): each node's matrix through its parents, of a document check_nodes passed."""
    d = Doc(doc, shown)
    nodes = d.items("nodes")
    parent = [-1] * len(nodes)
    for i, node in enumerate(nodes):
        for k in node.get("children", []):
            parent[k] = i
    return _worlds(_locals(d, nodes), parent, _depths(d, parent))
