"""Lighting precision: per-vertex (Gouraud) error falls with tessellation and exceeds per-fragment's
where the mesh is coarse; per-face shading is one normal per face."""

from __future__ import annotations

import itertools

import numpy as np

from lighthouse.exact.scene import reference_image
from lighthouse.scene import resolve, scene_from_text
from tests.helpers import STEP, covered, diff

SCENE = """
camera: {{position: [0, 0, 3.5], target: [0, 0, 0], fov: 45}}
lights: [{{type: point, position: [2, 2, 3]}}]
objects: [{{mesh: sphere, detail: {detail}, material: {{color: [0.8, 0.3, 0.2], ks: 0.5, shininess: 32}}}}]
shading: {{model: phong, precision: {precision}}}
render: {{size: [192, 192], background: [0, 0, 0, 0]}}
"""


def error(session, precision: str, detail: int) -> float:
    scene = resolve(scene_from_text(SCENE.format(precision=precision, detail=detail)))
    gl = session.render(scene)
    ref = reference_image(scene)
    return diff(gl, ref.rgba, covered(gl, ref.mask)).rmse


def test_vertex_error_falls_as_tessellation_rises(session):
    errors = [error(session, "vertex", d) for d in (12, 24, 48, 96)]
    assert all(a > 1.5 * b for a, b in itertools.pairwise(errors)), errors
    assert errors[-1] < 1.0 * STEP  # and it converges to the reference


def test_vertex_error_exceeds_fragment_error_at_low_tessellation(session):
    for detail in (12, 24):
        v, f = error(session, "vertex", detail), error(session, "fragment", detail)
        assert v > 3 * f, (detail, v / STEP, f / STEP)


def test_face_precision_is_one_normal_per_face(session):
    """With a directional light and Lambert (no view or position dependence), every pixel of a face
    has the same value: N.L of the face normal, which the CPU computes from the triangle itself."""
    text = """
camera: {position: [0, 0, 4], target: [0, 0, 0]}
lights: [{type: directional, direction: [-0.3, -0.5, -1]}]
objects: [{mesh: icosphere, detail: 1, material: {color: [1, 1, 1]}}]
shading: {model: lambert, precision: face}
render: {size: [160, 160], background: [0, 0, 0, 0]}
"""
    from lighthouse.scene.geometry import face_normals

    scene = resolve(scene_from_text(text))
    img = session.render(scene)
    mesh = scene.nodes[0].mesh
    n = face_normals(mesh.positions, mesh.faces)
    L = -np.array([-0.3, -0.5, -1]) / np.linalg.norm([-0.3, -0.5, -1])
    expected = np.maximum(n @ L, 0)
    found = np.unique(img[..., 0][img[..., 3] > 0])
    # Every value on screen is one face's N.L (edges included: no interpolation between faces).
    nearest = np.abs(found[:, None] - expected[None, :]).min(axis=1)
    assert nearest.max() < 1e-5, found[nearest >= 1e-5][:10]
    assert len(found) >= 20  # many distinct faces are visible
