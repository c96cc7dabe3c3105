"""Generated tangent frames (lighthouse/scene/tangents.py), against what each surface's texture
coordinates say by hand: the tangent is dP/du made perpendicular to the normal, w the sign that
makes w cross(N, T) point along +v."""

from __future__ import annotations

import numpy as np

from lighthouse.scene.geometry import MeshData
from lighthouse.scene.primitives import sphere
from lighthouse.scene.tangents import vertex_tangents


def quad(uvs) -> MeshData:
    p = [[-1, -1, 0], [1, -1, 0], [1, 1, 0], [-1, 1, 0]]
    return MeshData.build(p, [[0, 0, 1]] * 4, [[0, 1, 2], [0, 2, 3]], uvs)


def test_a_quad_s_tangent_runs_along_u_and_its_bitangent_along_v():
    m = vertex_tangents(quad([[0, 0], [1, 0], [1, 1], [0, 1]]))
    np.testing.assert_array_equal(m.tangents, [[1, 0, 0, 1]] * 4)
    np.testing.assert_array_equal(m.faces, [[0, 1, 2], [0, 2, 3]])  # nothing split: same vertices


def test_texture_coordinates_turned_a_quarter_turn_the_tangent_with_them():
    # u runs up the quad (+y) and v to the left (-x): T = +y, and z x y = -x is +v: w = +1.
    m = vertex_tangents(quad([[0, 1], [0, 0], [1, 0], [1, 1]]))
    np.testing.assert_allclose(m.tangents, [[0, 1, 0, 1]] * 4, atol=1e-7)


def test_a_mirrored_u_flips_the_tangent_and_the_handedness():
    # u runs along -x, v up: T = -x, and z x -x = -y is against +v: w = -1.
    m = vertex_tangents(quad([[1, 0], [0, 0], [0, 1], [1, 1]]))
    np.testing.assert_allclose(m.tangents, [[-1, 0, 0, -1]] * 4, atol=1e-7)


def test_a_mirror_seam_splits_its_vertices_one_copy_per_handedness():
    """u = |x| over a strip: the left cells' tangent is -x (w -1), the right's +x (w +1). Averaged
    across the seam's shared vertices they would cancel; split, every corner keeps its face's."""
    xs = [-1.0, 0.0, 1.0]
    p = [[x, y, 0.0] for y in (0.0, 1.0) for x in xs]
    uv = [[abs(x), y] for y in (0.0, 1.0) for x in xs]
    faces = [[0, 1, 4], [0, 4, 3], [1, 2, 5], [1, 5, 4]]
    m = vertex_tangents(MeshData.build(p, [[0, 0, 1]] * 6, faces, uv))
    assert len(m.positions) == 8  # the seam's two vertices, twice each
    corners = m.tangents[m.faces]
    np.testing.assert_allclose(corners[:2], np.broadcast_to([-1, 0, 0, -1], (2, 3, 4)), atol=1e-7)
    np.testing.assert_allclose(corners[2:], np.broadcast_to([1, 0, 0, 1], (2, 3, 4)), atol=1e-7)
    # Each copy is the same point, normal and texture coordinate: the surface is unchanged.
    np.testing.assert_array_equal(m.positions[m.faces], np.asarray(p, np.float32)[np.asarray(faces)])
    np.testing.assert_array_equal(m.uvs[m.faces], np.asarray(uv, np.float32)[np.asarray(faces)])


def test_texture_coordinates_without_area_leave_a_unit_tangent_across_the_normal():
    m = vertex_tangents(quad([[0.5, 0.5]] * 4))
    t = m.tangents[:, :3].astype(np.float64)
    np.testing.assert_allclose(np.linalg.norm(t, axis=1), 1.0, atol=1e-6)
    np.testing.assert_allclose(t @ [0, 0, 1], 0.0, atol=1e-7)
    assert np.isfinite(m.tangents).all()


def test_a_uv_sphere_s_tangents_are_its_analytic_dp_du():
    """The sphere's u = phi / 2 pi: dP/du runs along (cos phi, 0, -sin phi), w = +1. Each face's
    dP/du is its chord's, half a segment off the vertex's; where a vertex has faces on both sides
    the halves cancel (measured within 2.9e-4 rad at 32 bands). The seam's vertices are split by
    their texture coordinates (u = 0 and 1), so each has faces on one side only and keeps the half
    segment (measured 0.0489 rad against pi / 64 = 0.0491): MikkTSpace, which welds vertices only
    where the texture coordinates agree too, gives the same there."""
    m = vertex_tangents(sphere(32))
    p = m.positions.astype(np.float64)
    phi = np.arctan2(p[:, 0], p[:, 2])
    want = np.column_stack([np.cos(phi), np.zeros_like(phi), -np.sin(phi)])
    error = np.arccos(np.clip(np.sum(m.tangents[:, :3] * want, axis=1), -1, 1))
    body = np.abs(p[:, 1]) < 0.999  # the poles' own vertices have no dP/du
    seam = (m.uvs[:, 0] < 1e-6) | (m.uvs[:, 0] > 1 - 1e-6)
    assert error[body & ~seam].max() < 4e-4
    half_segment = np.pi / 64
    assert 0.95 * half_segment < error[body & seam].max() < 1.01 * half_segment
    np.testing.assert_array_equal(m.tangents[:, 3], 1.0)
