"""Matrix maths in one convention: column vectors, 4x4 float64 arrays in math order.

pyrr builds its matrices for row vectors (``p @ M``), so every pyrr result is transposed here,
once; nothing else in lighthouse calls pyrr. See docs/conventions.md.
"""

from __future__ import annotations

import math

import numpy as np
from pyrr import matrix44


def translation(t) -> np.ndarray:
    return matrix44.create_from_translation(np.asarray(t, dtype=np.float64)).T


def rotation_xyz(degrees) -> np.ndarray:
    """Rotation applying X first, then Y, then Z (about the local origin)."""
    rx, ry, rz = (math.radians(float(a)) for a in degrees)
    # pyrr's create_from_?_rotation use the opposite sign convention, hence the minus signs.
    mx = matrix44.create_from_x_rotation(-rx).T
    my = matrix44.create_from_y_rotation(-ry).T
    mz = matrix44.create_from_z_rotation(-rz).T
    return mz @ my @ mx


def scaling(s) -> np.ndarray:
    s = np.broadcast_to(np.asarray(s, dtype=np.float64), (3,))
    return matrix44.create_from_scale(s).T


def local_matrix(translate, rotate, scale) -> np.ndarray:
    """T @ R @ S: scale, then rotate, then translate."""
    return translation(translate) @ rotation_xyz(rotate) @ scaling(scale)


def local_matrices(translates, rotates, scales) -> np.ndarray:
    """local_matrix of N objects at once, (N, 4, 4): the same T @ Rz @ Ry @ Rx @ S, written out
    for column vectors (a 100 000-object scene would spend seconds in pyrr one matrix at a time)."""
    t = np.asarray(translates, dtype=np.float64).reshape(-1, 3)
    rx, ry, rz = np.radians(np.asarray(rotates, dtype=np.float64).reshape(-1, 3)).T
    s = np.broadcast_to(np.asarray(scales, dtype=np.float64).reshape(len(t), -1), (len(t), 3))
    cx, sx, cy, sy, cz, sz = np.cos(rx), np.sin(rx), np.cos(ry), np.sin(ry), np.cos(rz), np.sin(rz)
    r = np.empty((len(t), 3, 3))
    r[:, 0] = np.stack([cz * cy, cz * sy * sx - sz * cx, cz * sy * cx + sz * sx], axis=1)
    r[:, 1] = np.stack([sz * cy, sz * sy * sx + cz * cx, sz * sy * cx - cz * sx], axis=1)
    r[:, 2] = np.stack([-sy, cy * sx, cy * cx], axis=1)
    m = np.zeros((len(t), 4, 4))
    m[:, :3, :3] = r * s[:, None, :]  # R @ diag(s): column j scaled by s_j
    m[:, :3, 3] = t
    m[:, 3, 3] = 1.0
    return m


def look_at(eye, target, up) -> np.ndarray:
    return matrix44.create_look_at(
        np.asarray(eye, dtype=np.float64),
        np.asarray(target, dtype=np.float64),
        np.asarray(up, dtype=np.float64),
    ).T


def perspective(fov_y: float, aspect: float, near: float, far: float) -> np.ndarray:
    return matrix44.create_perspective_projection(fov_y, aspect, near, far, dtype=np.float64).T


def orthographic(height: float, aspect: float, near: float, far: float) -> np.ndarray:
    h = height / 2.0
    w = h * aspect
    return matrix44.create_orthogonal_projection(-w, w, -h, h, near, far, dtype=np.float64).T


def normal_matrix(m: np.ndarray) -> np.ndarray:
    """Inverse transpose of the 3x3 part: what carries normals through ``m``, divided by its own
    scale (the cube root of its determinant) so that normals stay near unit length at any scene
    scale; only their direction matters, and a 1e-16 long normal would fall under the shaders'
    zero-length guard (tests/stability/test_scene_scale.py)."""
    n = np.linalg.inv(m[:3, :3]).T
    return n / abs(np.linalg.det(n)) ** (1.0 / 3.0)


def transform_point(m: np.ndarray, p) -> np.ndarray:
    v = m @ np.append(np.asarray(p, dtype=np.float64), 1.0)
    return v[:3] / v[3]


def transform_direction(m: np.ndarray, d) -> np.ndarray:
    return m[:3, :3] @ np.asarray(d, dtype=np.float64)


def is_uniform_scale(m: np.ndarray, tol: float = 1e-6) -> bool:
    """True when the 3x3 part is a rotation times a uniform scale (angles are preserved)."""
    a = m[:3, :3]
    g = a.T @ a
    s = np.trace(g) / 3.0
    # The tolerance scales with s itself: a floor on it (once 1e-30) called every map under a
    # scale of 1e-15 uniform (tests/handderived/test_maths_by_hand.py).
    return bool(np.allclose(g, s * np.eye(3), atol=tol * max(s, np.finfo(np.float64).tiny)))


def mirrors(m: np.ndarray) -> bool:
    """Whether the matrix turns space inside out (a negative determinant: a glTF node's scale of
    -1, say): its triangles' winding is then reversed on screen, so their front faces are the
    clockwise ones (glTF 2.0, 3.7.4; GL's culling and gl_FrontFacing follow the winding)."""
    return bool(np.linalg.det(m[:3, :3]) < 0)


def uniform_scale_factor(m: np.ndarray) -> float:
    return float(abs(np.linalg.det(m[:3, :3])) ** (1.0 / 3.0))


def gl_bytes(m: np.ndarray) -> bytes:
    """A matrix as the column-major float32 bytes that a GLSL mat3/mat4 uniform expects."""
    return np.ascontiguousarray(m.T, dtype=np.float32).tobytes()


def normalize(v) -> np.ndarray:
    """Unit vector, or zero for a zero-length vector (never NaN)."""
    v = np.asarray(v, dtype=np.float64)
    n = float(np.linalg.norm(v))
    return v / n if n > 0 else np.zeros_like(v)
