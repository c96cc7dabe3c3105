"""detail: auto picks a primitive's level and keeps what else the object asks of its mesh: a
sphere with normals: flat is drawn with each face's own normal at any level auto chooses."""

from __future__ import annotations

import numpy as np

from lighthouse.scene import resolve, scene_from_text


def test_auto_detail_keeps_flat_normals():
    text = (
        "camera: {position: [0, 0, 4], target: [0, 0, 0]}\n"
        "objects: [{mesh: sphere, detail: auto, normals: flat}, {mesh: sphere, detail: auto, translate: [3, 0, 0]}]\n"
        "render: {size: [128, 128]}\n"
    )
    flat, smooth = resolve(scene_from_text(text)).nodes
    assert flat.auto is not None and smooth.auto is not None  # auto chose both levels
    for node, want_flat in ((flat, True), (smooth, False)):
        m = node.mesh
        tri = m.positions[m.faces].astype(np.float64)
        face = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
        keep = np.linalg.norm(face, axis=1) > 1e-9  # the poles' degenerate faces have no normal
        face = face[keep] / np.linalg.norm(face[keep], axis=1, keepdims=True)
        n = m.normals[m.faces][keep]  # each corner's normal against its face's
        agree = np.abs(np.sum(n * face[:, None, :], axis=-1) - 1.0).max()
        assert (agree < 1e-5) == want_flat, agree
