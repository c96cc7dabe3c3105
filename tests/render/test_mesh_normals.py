"""Creased normals as drawn: a cube from an STL (facet normals only) is flat on every face at
vertex and fragment precision, while an icosphere from an STL stays smooth. Orthographic view and
a directional light, so that a flat face's Lambert colour is one number (N.L is constant on it)."""

from __future__ import annotations

import numpy as np
import pytest
import trimesh

from lighthouse.scene import load_scene, resolve
from tests.handderived.hand import local
from tests.helpers import STEP
from tests.mesh_builders import box_triangles, write_stl

LIGHT = np.array([-0.3, -0.4, -1.0])
SCENE = """
camera: {position: [0, 0, 5], target: [0, 0, 0], projection: orthographic, height: 2.5}
lights: [{type: directional, direction: [-0.3, -0.4, -1]}]
objects: [{mesh: MESH, rotate: ROTATE, normals: NORMALS}]
shading: {model: lambert, precision: PRECISION}
render: {size: [128, 128], background: [0, 0, 0, 0]}
"""
ROTATE = (30, 40, 0)


def render(session, tmp_path, mesh, precision="fragment", normals="auto", rotate=(0, 0, 0)):
    text = SCENE.replace("MESH", mesh).replace("PRECISION", precision).replace("NORMALS", normals)
    (tmp_path / "s.yaml").write_text(text.replace("ROTATE", str(list(rotate))))
    return session.render(resolve(load_scene(tmp_path / "s.yaml")))


def face_values() -> np.ndarray:
    """Lambert (albedo 0.8, light 1) of each of the rotated cube's six faces, in NumPy."""
    r = local((0, 0, 0), ROTATE, (1, 1, 1))[:3, :3]
    normals = np.concatenate([np.eye(3), -np.eye(3)]) @ r.T
    to_light = -LIGHT / np.linalg.norm(LIGHT)
    return 0.8 * np.maximum(normals @ to_light, 0.0)


@pytest.mark.parametrize("precision", ["fragment", "vertex"])
def test_a_cube_from_stl_is_flat_on_every_face(session, tmp_path, precision):
    write_stl(tmp_path / "cube.stl", *box_triangles(1.2))
    img = render(session, tmp_path, "cube.stl", precision, rotate=ROTATE)
    pixels = img[..., 0][img[..., 3] > 0]
    visible = [v for v in face_values() if v > 0]
    # Every covered pixel is one of the faces' single values (within half a step)...
    nearest = np.min(np.abs(pixels[:, None] - np.array(visible)[None]), axis=1)
    assert nearest.max() < 0.5 * STEP, f"a pixel {nearest.max() / STEP:.1f} steps from every face's value"
    # ... and each face lit by the light shows over many pixels: zero variance within a face.
    counts = [(np.abs(pixels - v) < 0.5 * STEP).sum() for v in visible]
    assert min(counts) > 300, counts


def test_the_same_cube_smoothed_is_not_flat(session, tmp_path):
    """The check above can fail: normals: smooth averages across the cube's edges."""
    write_stl(tmp_path / "cube.stl", *box_triangles(1.2))
    img = render(session, tmp_path, "cube.stl", normals="smooth", rotate=ROTATE)
    pixels = img[..., 0][img[..., 3] > 0]
    nearest = np.min(np.abs(pixels[:, None] - face_values()[None]), axis=1)
    assert (nearest > 0.5 * STEP).mean() > 0.5


def sphere_error(session, tmp_path, normals: str) -> float:
    """RMSE, in steps, of the render against Lambert on the exact unit sphere, inside 0.9 of its
    radius (the silhouette, where facets and circle differ, left out)."""
    s = trimesh.creation.icosphere(subdivisions=3)
    write_stl(tmp_path / "ball.stl", s.vertices, s.faces)
    img = render(session, tmp_path, "ball.stl", normals=normals)
    c = ((np.arange(128) + 0.5) / 128 * 2 - 1) * 1.25
    x, y = np.meshgrid(c, -c)  # row 0 at the top: +y
    r2 = x * x + y * y
    inside = r2 < 0.81
    n = np.stack([x, y, np.sqrt(np.clip(1 - r2, 0, 1))], -1)
    expected = 0.8 * np.maximum(n @ (-LIGHT / np.linalg.norm(LIGHT)), 0)
    return float(np.sqrt(np.mean((img[..., 0][inside] - expected[inside]) ** 2)) / STEP)


def test_an_icosphere_from_stl_stays_smooth(session, tmp_path):
    # Its faces meet at about 8 degrees, under the 30 of the crease: one smooth surface. Measured:
    # 0.53 steps (the facets lie inside the sphere); its flat facets 4.4 steps.
    assert sphere_error(session, tmp_path, "auto") < 1.0
    assert sphere_error(session, tmp_path, "flat") > 3.0
