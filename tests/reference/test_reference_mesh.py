"""The reference's triangle caster by hand: hits, barycentric weights, facing and interpolated
attributes of a triangle whose numbers are worked out here."""

from __future__ import annotations

import numpy as np

from lighthouse.exact.mesh import RefMesh, nearest_hits, surface
from lighthouse.exact.rays import RefCamera, RefLight, RefMaterial, RefObject, render_reference

TRI = RefMesh(
    positions=np.array([[0.0, 0, 0], [2, 0, 0], [0, 2, 0]]),
    faces=np.array([[0, 1, 2]]),
    normals=np.array([[0.0, 0, 1], [1, 0, 0], [0, 1, 0]]),
    colors=np.array([[1.0, 0, 0], [0, 1, 0], [0, 0, 1]]),
)


def test_a_ray_hits_at_its_barycentric_point():
    o = np.array([[0.5, 0.5, 3.0], [1.5, 1.5, 3.0]])  # the second passes outside (u + v = 1.5)
    d = np.array([[0.0, 0, -1], [0, 0, -1]])
    t, face, u, v = nearest_hits(TRI, o, d)
    assert t[0] == 3.0 and face[0] == 0 and np.isnan(t[1]) and face[1] == -1
    # P = (0.5, 0.5) = A + u (B - A) + v (C - A) with B - A = (2, 0), C - A = (0, 2): u = v = 0.25.
    assert (u[0], v[0]) == (0.25, 0.25)


def test_attributes_are_weighted_by_the_hit_and_a_back_face_is_seen():
    o = np.array([[0.5, 0.5, 3.0], [0.5, 0.5, -3.0]])
    d = np.array([[0.0, 0, -1], [0, 0, 1]])
    normal, back, colors = surface(TRI, o, d)
    np.testing.assert_allclose(normal, [[0.25, 0.25, 0.5]] * 2)  # 0.5 n_A + 0.25 n_B + 0.25 n_C
    np.testing.assert_allclose(colors, [[0.5, 0.25, 0.25]] * 2)
    assert back.tolist() == [False, True]  # counter-clockwise from +z: the underside is its back


def test_the_nearest_of_two_triangles_wins():
    two = RefMesh(
        np.array([[0.0, 0, 0], [2, 0, 0], [0, 2, 0], [0, 0, 1], [2, 0, 1], [0, 2, 1]]),
        np.array([[0, 1, 2], [3, 4, 5]]),
    )
    t, face, _, _ = nearest_hits(two, np.array([[0.5, 0.5, 3.0]]), np.array([[0.0, 0, -1]]))
    assert (t[0], face[0]) == (2.0, 1)


def test_a_lit_mesh_is_shaded_with_its_vertex_colours():
    """Lambert, light along -z, the triangle's flat normal (no normals given): the colour at a
    pixel is the material colour times the interpolated vertex colour."""
    mesh = RefMesh(TRI.positions * 0.5 - [0.6, 0.6, 0], TRI.faces, None, TRI.colors)
    obj = RefObject("mesh", np.eye(4), RefMaterial((0.5, 1.0, 1.0), 0, 1, 0, 1), "lambert", mesh=mesh)
    cam = RefCamera((0, 0, 5), (0, 0, 0), (0, 1, 0), projection="orthographic", height=2.0)
    img = render_reference(cam, [obj], [RefLight("directional", (1, 1, 1), direction=(0, 0, -1))], (2, 2))
    # Only the bottom-left pixel centre (-0.5, -0.5) is inside: u = v = 0.1 from corner A, so
    # (0.8 red + 0.1 green + 0.1 blue) times the material (0.5, 1, 1).
    assert img.mask.tolist() == [[False, False], [True, False]]
    np.testing.assert_allclose(img.rgba[1, 0], [0.4, 0.1, 0.1, 1], rtol=1e-6)
