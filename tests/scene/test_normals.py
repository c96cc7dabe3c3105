"""``normals:`` and ``crease_angle``: a file without normals is smooth within the crease angle and
hard beyond it; smooth, flat and file choose outright; primitives keep theirs under auto."""

from __future__ import annotations

import math

import numpy as np
import pytest

from lighthouse.scene import load_scene, resolve
from lighthouse.scene.geometry import MeshData, creased_normals, face_normals, hull_normals
from tests.mesh_builders import box_triangles, write_stl


def roof(dihedral: float) -> tuple[MeshData, np.ndarray, np.ndarray]:
    """Two triangles sharing the ridge (0,0,0)-(1,0,0), their normals ``dihedral`` degrees apart."""
    h = math.radians(dihedral) / 2
    p = np.array([[0, 0, 0], [1, 0, 0], [0.5, -math.cos(h), math.sin(h)], [0.5, math.cos(h), math.sin(h)]])
    faces = np.array([[0, 1, 3], [1, 0, 2]])
    mesh = MeshData.build(p, np.zeros_like(p), faces)
    n = face_normals(mesh.positions, mesh.faces)
    assert n[0, 2] > 0 and n[1, 2] > 0  # both face up (+z): the winding is right
    return mesh, n[0], n[1]


def ridge_normals(mesh: MeshData) -> np.ndarray:
    on_ridge = np.abs(mesh.positions[:, 1]) < 1e-6
    return np.unique(np.round(mesh.normals[on_ridge], 6), axis=0)


def test_a_dihedral_under_the_crease_angle_is_smooth():
    mesh, _, _ = roof(20)
    out = creased_normals(mesh, 30)
    assert len(out.positions) == 4  # nothing split
    # Equal corner angles either side: the ridge's normal is the bisector, +z.
    np.testing.assert_allclose(ridge_normals(out), [[0, 0, 1]], atol=1e-6)


def test_a_dihedral_over_the_crease_angle_is_a_hard_edge():
    mesh, n0, n1 = roof(40)
    out = creased_normals(mesh, 30)
    assert len(out.positions) == 6  # both ridge vertices split in two
    expected = np.unique(np.round(np.array([n0, n1]), 6), axis=0)
    np.testing.assert_allclose(ridge_normals(out), expected, atol=1e-6)
    assert abs(math.degrees(math.acos(float(np.dot(n0, n1)))) - 40) < 1e-4  # float32 positions


@pytest.mark.parametrize("angle,ridge", [(39.9, 2), (40.1, 1)])
def test_the_boundary_is_the_angle_itself(angle, ridge):
    assert len(ridge_normals(creased_normals(roof(40)[0], angle))) == ridge


def load(tmp_path, objects: str):
    (tmp_path / "s.yaml").write_text(f"objects: {objects}\n")
    return resolve(load_scene(tmp_path / "s.yaml")).nodes


def test_a_cube_from_stl_is_flat_on_every_face(tmp_path):
    write_stl(tmp_path / "cube.stl", *box_triangles())
    (node,) = load(tmp_path, "[{mesh: cube.stl}]")
    m = node.mesh
    # Every corner of every face carries exactly that face's normal: no edge of the cube is smoothed.
    per_corner = np.repeat(face_normals(m.positions, m.faces)[:, None], 3, axis=1)
    np.testing.assert_allclose(m.normals[m.faces], per_corner, atol=1e-6)
    assert len(np.unique(np.round(m.normals, 6), axis=0)) == 6
    assert m.closed  # welded by position, every edge has its opposite: culling stays on


def test_an_icosphere_from_stl_stays_smooth(tmp_path):
    import trimesh

    s = trimesh.creation.icosphere(subdivisions=3)
    write_stl(tmp_path / "ball.stl", s.vertices, s.faces)
    (node,) = load(tmp_path, "[{mesh: ball.stl}]")
    radial = node.mesh.positions / np.linalg.norm(node.mesh.positions, axis=1, keepdims=True)
    # Its faces meet at about 8 degrees: every corner averages its neighbours, close to radial.
    assert np.sum(node.mesh.normals * radial, axis=1).min() > 0.999


def test_smooth_flat_and_file_choose_outright(tmp_path):
    write_stl(tmp_path / "cube.stl", *box_triangles())
    (tmp_path / "tilt.obj").write_text(
        "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0.6 0 0.8\nf 1//1 2//1 3//1\n"
    )
    smooth, flat, kept, auto = load(
        tmp_path,
        "[{mesh: cube.stl, normals: smooth}, {mesh: tilt.obj, normals: flat}, "
        "{mesh: tilt.obj, normals: file}, {mesh: tilt.obj}]",
    )
    corners = np.abs(smooth.mesh.normals)
    np.testing.assert_allclose(corners, np.full_like(corners, 1 / math.sqrt(3)), atol=1e-6)
    np.testing.assert_allclose(flat.mesh.normals, np.tile([0, 0, 1], (3, 1)), atol=1e-6)
    for node in (kept, auto):  # the file's own, however far from the face's
        np.testing.assert_allclose(node.mesh.normals, np.tile([0.6, 0, 0.8], (3, 1)), atol=1e-6)


def test_primitives_keep_their_normals_unless_asked(tmp_path):
    sphere, flat_sphere, cube, smooth_cube = load(
        tmp_path,
        "[{mesh: sphere}, {mesh: sphere, normals: flat}, {mesh: cube, normals: auto}, "
        "{mesh: cube, normals: smooth}]",
    )
    p = sphere.mesh.positions
    np.testing.assert_allclose(sphere.mesh.normals, p / np.linalg.norm(p, axis=1, keepdims=True), atol=1e-6)
    f = flat_sphere.mesh
    per_corner = f.normals[f.faces]  # every corner of a face carries that face's normal
    np.testing.assert_allclose(per_corner, np.repeat(face_normals(f.positions, f.faces)[:, None], 3, 1),
                               atol=1e-5)
    assert len(np.unique(np.round(cube.mesh.normals, 6), axis=0)) == 6
    assert len(np.unique(np.round(smooth_cube.mesh.normals, 6), axis=0)) == 8


def test_the_hull_of_a_creased_cube_still_closes(tmp_path):
    write_stl(tmp_path / "cube.stl", *box_triangles())
    (node,) = load(tmp_path, "[{mesh: cube.stl}]")
    hull = hull_normals(node.mesh)
    # Every copy of a corner is pushed the same way, along its diagonal: no crack opens.
    diagonal = np.sign(node.mesh.positions) / math.sqrt(3)
    np.testing.assert_allclose(hull, diagonal, atol=1e-6)


def test_a_files_broken_normals_are_mended_and_the_rest_kept(tmp_path):
    # Two triangles in z = 0: one with a zero and a flipped normal, one with a custom tilted one.
    (tmp_path / "m.obj").write_text(
        "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nvn 0 0 0\nvn 0 0 -1\nvn 0.6 0 0.8\n"
        "f 1//1 2//2 3//3\nf 2//3 4//3 3//3\n"
    )
    (node,) = load(tmp_path, "[{mesh: m.obj}]")
    m = node.mesh
    np.testing.assert_allclose(m.normals[m.faces[0, :2]], [[0, 0, 1], [0, 0, 1]], atol=1e-6)  # mended
    np.testing.assert_allclose(m.normals[m.faces[1]], np.tile([0.6, 0, 0.8], (3, 1)), atol=1e-6)  # kept
