"""A glTF's parts at two edges the corpus leaves: the count of points-and-lines primitives in
--explain's list (one primitive, two), and flat normals where the file gives none (glTF 2.0
3.7.2.1: flat, whatever the angle between faces; not creased at some small angle)."""

from __future__ import annotations

import numpy as np
import pytest

from lighthouse.scene import resolve, scene_from_text
from tests.mesh_builders import quad, write_gltf


def nodes(tmp_path, name="m.gltf"):
    return resolve(scene_from_text(f"objects: [{{mesh: {name}}}]", str(tmp_path / "s.yaml"))).nodes


@pytest.mark.parametrize(("points", "said"), [(1, "1 primitive"), (2, "2 primitives")])
def test_the_points_and_lines_not_drawn_are_counted(tmp_path, points, said):
    write_gltf(tmp_path / "m.gltf", [quad()] * (1 + points), [{"mesh": k} for k in range(1 + points)])
    path = tmp_path / "m.gltf"
    text = path.read_text()
    for k in range(1, 1 + points):  # every mesh after the first draws points
        text = text.replace(
            f'"name": "mesh{k}", "primitives": [{{', f'"name": "mesh{k}", "primitives": [{{"mode": 0, ', 1
        )
    path.write_text(text)
    assert f"points and lines ({said})" in nodes(tmp_path)[0].unused


def test_a_gltf_without_normals_is_flat_even_where_faces_nearly_agree(tmp_path):
    """Two triangles folded by half a degree along their shared edge: each keeps its own face
    normal (0.5 degrees apart), as glTF asks of a primitive without NORMAL."""
    fold = np.radians(0.5)
    positions = [[0, 0, 0], [1, 0, 0], [0, 1, 0], [1, 0, 0], [1 + np.cos(fold), 0, np.sin(fold)], [0, 1, 0]]
    mesh = {"positions": positions, "indices": [0, 1, 2, 3, 4, 5]}
    write_gltf(tmp_path / "m.gltf", [mesh], [{"mesh": 0}])
    [node] = nodes(tmp_path)
    p = np.asarray(positions, dtype=np.float64).reshape(2, 3, 3)
    faces = np.cross(p[:, 1] - p[:, 0], p[:, 2] - p[:, 0])
    faces /= np.linalg.norm(faces, axis=1, keepdims=True)
    got = np.asarray(node.mesh.normals, dtype=np.float64)[np.asarray(node.mesh.faces)]
    got /= np.linalg.norm(got, axis=2, keepdims=True)
    np.testing.assert_allclose(got, np.repeat(faces[:, None], 3, axis=1), atol=1e-6)  # float32
    assert np.degrees(np.arccos(faces[0] @ faces[1])) < 1.0  # the faces nearly agree
