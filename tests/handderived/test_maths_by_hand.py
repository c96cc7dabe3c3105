"""``lighthouse.maths`` against matrices written out here (gluLookAt, gluPerspective, glOrtho),
and its contract: float64 results whatever the input's type (a float32 readback, ints)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from lighthouse import maths
from tests.handderived.hand import local, rx, ry, rz

F32 = np.float32


def test_translation_scaling_rotation_as_written():
    np.testing.assert_array_equal(maths.translation(np.array([1, 2, 3], F32))[:, 3], [1, 2, 3, 1])
    np.testing.assert_array_equal(maths.scaling(np.array([2, 3, 4], F32)), np.diag([2, 3, 4, 1.0]))
    np.testing.assert_array_equal(maths.scaling(2), np.diag([2, 2, 2, 1.0]))
    for a in ((30, 0, 0), (0, 30, 0), (0, 0, 30), (10, 20, 30)):
        np.testing.assert_allclose(maths.rotation_xyz(a), rz(a[2]) @ ry(a[1]) @ rx(a[0]), atol=1e-15)


def test_every_result_is_float64_even_from_float32_inputs():
    """float32 inputs must not make float32 matrices: the hierarchy composes them, and a 1e-7
    relative error at 1e6 units is a tenth of a unit."""
    v = np.array([0.1, 0.2, 0.3], F32)
    results = [
        maths.translation(v),
        maths.scaling(v),
        maths.look_at(np.array([1, 2, 3], F32), np.array([0.1, 0, 0], F32), np.array([0, 1, 0], F32)),
        maths.perspective(F32(45), F32(1.5), F32(0.1), F32(100)),
        maths.orthographic(F32(2), F32(1.5), F32(0.1), F32(100)),
        maths.transform_point(np.eye(4), v),
        maths.transform_direction(np.eye(4), v),
        maths.normalize(v),
    ]
    assert all(r.dtype == np.float64 for r in results), [r.dtype for r in results]
    np.testing.assert_array_equal(maths.translation(v)[:3, 3], v.astype(np.float64))


def glu_look_at(eye, target, up):
    f = (target - eye) / np.linalg.norm(target - eye)
    s = np.cross(f, up)
    s /= np.linalg.norm(s)
    u = np.cross(s, f)
    m = np.eye(4)
    m[0, :3], m[1, :3], m[2, :3] = s, u, -f
    return m @ np.array([[1, 0, 0, -eye[0]], [0, 1, 0, -eye[1]], [0, 0, 1, -eye[2]], [0, 0, 0, 1.0]])


def test_look_at_is_glu_look_at():
    eye, target, up = np.array([1.0, 2, 3]), np.array([-0.5, 0.2, 0.1]), np.array([0.1, 1, 0])
    np.testing.assert_allclose(maths.look_at(eye, target, up), glu_look_at(eye, target, up), atol=1e-12)


def test_perspective_is_glu_perspective():
    fov, aspect, n, f = 50.0, 1.6, 0.3, 70.0
    c = 1 / math.tan(math.radians(fov) / 2)
    expected = np.array(
        [[c / aspect, 0, 0, 0], [0, c, 0, 0], [0, 0, (f + n) / (n - f), 2 * f * n / (n - f)], [0, 0, -1, 0]]
    )
    np.testing.assert_allclose(maths.perspective(fov, aspect, n, f), expected, atol=1e-12)


def test_orthographic_is_a_box_of_height_by_height_times_aspect():
    h, aspect, n, f = 3.0, 1.6, 0.5, 20.0
    expected = np.diag([2 / (h * aspect), 2 / h, -2 / (f - n), 1.0])
    expected[2, 3] = -(f + n) / (f - n)
    np.testing.assert_allclose(maths.orthographic(h, aspect, n, f), expected, atol=1e-12)


@pytest.mark.parametrize("scale", [1e-6, 1.0, 3e5])
def test_normal_matrix_is_the_inverse_transpose_divided_by_its_scale(scale):
    m = local((1, 2, 3), (20, 30, 40), (scale, 2 * scale, 0.5 * scale))
    n = maths.normal_matrix(m)
    it = np.linalg.inv(m[:3, :3]).T
    np.testing.assert_allclose(n / np.linalg.norm(n[:, 0]), it / np.linalg.norm(it[:, 0]), rtol=1e-9)
    assert abs(np.linalg.det(n)) == pytest.approx(1.0)  # unit determinant whatever the scene's scale


def test_transform_point_divides_by_w_and_directions_ignore_translation():
    m = np.array([[2, 0, 0, 1], [0, 2, 0, 0], [0, 0, 2, 0], [0, 0, 1, 2.0]])  # projective: w = z + 2
    np.testing.assert_allclose(maths.transform_point(m, [1, 1, 2]), [3 / 4, 2 / 4, 4 / 4])
    np.testing.assert_allclose(maths.transform_direction(m, [1, 1, 2]), [2, 2, 4])


def test_is_uniform_scale_at_every_scale():
    for s in (1e-20, 1.0, 1e20):
        assert maths.is_uniform_scale(local((5, 6, 7), (20, 30, 40), (s, s, s)))
        assert not maths.is_uniform_scale(local((0, 0, 0), (20, 30, 40), (s, 1.01 * s, s)))
    assert not maths.is_uniform_scale(local((0, 0, 0), (0, 0, 0), (1, 1, 1 + 1e-4)))
    assert maths.is_uniform_scale(local((0, 0, 0), (0, 0, 0), (1, 1, 1 + 1e-8)))
    # The translation column and the projective row are not part of the linear map.
    m = np.eye(4)
    m[3, :3] = (0.5, 0.5, 0.5)
    assert maths.is_uniform_scale(m)


def test_normalize_and_its_zero():
    np.testing.assert_allclose(maths.normalize([3, 0, 4]), [0.6, 0, 0.8])
    z = maths.normalize(np.zeros(3, F32))
    assert z.dtype == np.float64 and np.array_equal(z, np.zeros(3)) and not np.any(np.isnan(z))
    assert maths.normalize([0, 0, 0]).shape == (3,)


def test_gl_bytes_are_column_major_float32():
    m = np.arange(16, dtype=np.float64).reshape(4, 4)
    assert np.frombuffer(maths.gl_bytes(m), F32).tolist() == m.T.ravel().tolist()
    assert maths.uniform_scale_factor(np.diag([2, 2, 2, 1.0])) == pytest.approx(2.0)
