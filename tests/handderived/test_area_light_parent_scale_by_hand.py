"""A rect light under a parent scaled differently along each axis (lighthouse/scene/lights/rect.py):
its world size, normal and up worked out by hand from the parent's matrix (docs/conventions.md:
the axes carried by the world matrix, the normal the carried plane's, the size scaled with the
carried axes), and the floor's irradiance under it.

Level over the floor, the irradiance has a closed form: for a point at height h below the corner
of a parallel rectangle X by Z, the projected solid angle is (Lambert; the form factor times pi)

    G(X, Z) = 1/2 [X / sqrt(h^2 + X^2) atan(Z / sqrt(h^2 + X^2)) + Z / sqrt(h^2 + Z^2) atan(X / sqrt(h^2 + Z^2))],

odd in X and in Z, so a rectangle [x0, x1] x [z0, z1] seen from any point below its plane gives
G(x1, z1) - G(x0, z1) - G(x1, z0) + G(x0, z0) with the corners relative to the point. Tilted, the
floor's irradiance is Lambert's polygon sum F = 1/2 sum_i theta_i g_i (docs/conventions.md) over
the corners worked out here. A parent whose x and z scales are swapped for each other gives a
rectangle of other proportions: 1.5 x 0.6 becomes 0.3 x 3.
"""

from __future__ import annotations

import math

import numpy as np

from lighthouse.scene import resolve, scene_from_text
from lighthouse.scene.lights.rect import RectWorldLight
from tests.handderived.floor import SCENE, world_points

N = np.array([0.0, 1.0, 0.0])
ALBEDO = np.array([0.8, 0.6, 1.0])
WHITE = "{color: [0.8, 0.6, 1.0], ka: 0, kd: 1, ks: 0}"
RADIANCE = 0.9 * np.array([1.0, 0.7, 0.4])  # colour times intensity


def floor_scene(light: str, parent: str) -> str:
    """floor.py's scene (orthographic, from straight above) with a transform-only parent added."""
    text = SCENE.format(lights=light, material=WHITE, model="lambert", shading="")
    return text.replace("objects: [", f"objects: [{{name: rig, mesh: null, {parent}}}, ")


def render(session, text: str) -> tuple[np.ndarray, RectWorldLight]:
    scene = resolve(scene_from_text(text))
    img = session.render(scene)
    assert np.all(img[..., 3] == 1.0)
    (light,) = scene.lights
    return img[..., :3].astype(np.float64), light


def row(z: float) -> int:
    """The image row over floor z (floor.py: 48 rows over z from -2 at the top to 2)."""
    return round((z + 2) / 4 * 48 - 0.5)


def col(x: float) -> int:
    """The image column over floor x (64 columns over x from -8/3 to 8/3)."""
    return round((x / (8 / 3) + 1) * 32 - 0.5)


def G(X, Z, h):
    ax, az = np.sqrt(h * h + X * X), np.sqrt(h * h + Z * Z)
    return 0.5 * (X / ax * np.arctan(Z / ax) + Z / az * np.arctan(X / az))


LEVEL = "{type: rect, parent: rig, position: [0, 0.2, 0], direction: [0, -1, 0], up: [0, 0, -1], size: [0.6, 1.2], color: [1, 0.7, 0.4], intensity: 0.9}"
LEVEL_PARENT = "translate: [0.2, 1.0, -0.1], scale: [2.5, 1, 0.5]"


def test_a_level_rect_under_a_stretched_parent_by_hand(session):
    """Width along up x n = (0, 0, -1) x (0, -1, 0) = (-1, 0, 0), scaled 2.5: 0.6 -> 1.5; height
    along -z, scaled 0.5: 1.2 -> 0.6; centre (0.2, 1.0 + 0.2, -0.1); the normal stays -y."""
    img, light = render(session, floor_scene(LEVEL, LEVEL_PARENT))
    np.testing.assert_allclose(light.size, (1.5, 0.6), rtol=1e-12)
    np.testing.assert_allclose(light.position, (0.2, 1.2, -0.1), atol=1e-12)
    np.testing.assert_allclose(light.direction, (0, -1, 0), atol=1e-12)
    np.testing.assert_allclose(light.up, (0, 0, -1), atol=1e-12)
    P = world_points()
    x0, x1, z0, z1, h = 0.2 - 0.75, 0.2 + 0.75, -0.1 - 0.3, -0.1 + 0.3, 1.2
    X0, X1, Z0, Z1 = x0 - P[..., 0], x1 - P[..., 0], z0 - P[..., 2], z1 - P[..., 2]
    psa = G(X1, Z1, h) - G(X0, Z1, h) - G(X1, Z0, h) + G(X0, Z0, h)
    # Straight below the centre, four corner rectangles 0.75 x 0.3 at h = 1.2: sqrt(2.0025) =
    # 1.41510, sqrt(1.53) = 1.23693, G = 1/2 (0.53000 atan 0.21200 + 0.24254 atan 0.60634)
    # = 1/2 (0.53000 x 0.20891 + 0.24254 x 0.54507) = 0.12146.
    assert math.isclose(4 * G(0.75, 0.3, 1.2), 0.48584, abs_tol=5e-5)
    assert abs(psa.max() - 0.48584) < 0.002  # at the pixel nearest below the centre
    # The closed form is Lambert's polygon sum (the tilted test's) for a level rectangle.
    corners = np.array([[x0, h, z0], [x1, h, z0], [x1, h, z1], [x0, h, z1]])
    np.testing.assert_allclose(polygon_irradiance(P, corners), psa, rtol=0, atol=1e-12)
    expected = ALBEDO * RADIANCE * psa[..., None]
    # Measured on llvmpipe: 1.4e-6 at most (the largest value 0.35); tolerance 3x.
    np.testing.assert_allclose(img, expected, rtol=0, atol=4e-6)
    # The proportions show in the image: 0.6 from below the centre along x (the long side) the
    # floor is brighter than 0.6 along z (measured 0.278 and 0.230).
    assert img[row(-0.1), col(0.2 + 0.6), 0] > 1.15 * img[row(-0.1 + 0.6), col(0.2), 0]


def polygon_irradiance(P: np.ndarray, corners: np.ndarray) -> np.ndarray:
    """N . F with F = 1/2 sum_i theta_i g_i, g_i = normalize(v_{i+1} x v_i), v_i = corner i - P
    (corners counter-clockwise about the emitting normal; the whole rect above the floor)."""
    v = corners[None, None] - P[..., None, :]  # (H, W, 4, 3)
    a, b = v, np.roll(v, -1, axis=-2)
    ua, ub = a / np.linalg.norm(a, axis=-1, keepdims=True), b / np.linalg.norm(b, axis=-1, keepdims=True)
    theta = np.arccos(np.clip((ua * ub).sum(-1), -1, 1))
    g = np.cross(ub, ua)
    g /= np.linalg.norm(g, axis=-1, keepdims=True)
    return 0.5 * (theta * (g @ N)).sum(-1)


TILTED = "{type: rect, parent: rig, position: [0, 0.3, 0], direction: [0, -1, 1], up: [0, 1, 1], size: [0.4, 0.6], color: [1, 0.7, 0.4], intensity: 0.9}"
TILTED_PARENT = "translate: [-0.3, 1.0, 0.2], scale: [2, 1, 3]"


def test_a_tilted_rect_under_a_stretched_parent_by_hand(session):
    """Local n = (0, -1, 1)/sqrt 2, up = (0, 1, 1)/sqrt 2, width axis up x n = (1, 0, 0). Through
    S = diag(2, 1, 3): width (2, 0, 0), length 2; up (0, 1, 3)/sqrt 2, length sqrt 5; the carried
    plane's normal (2, 0, 0) x (0, 1, 3) = (0, -6, 2): (0, -3, 1)/sqrt 10, which is not S n
    normalized ((0, -1, 3)/sqrt 10: a normal goes with the inverse transpose). Up is already
    perpendicular to it ((0, 1, 3) . (0, -3, 1) = 0): (0, 1, 3)/sqrt 10. Size 0.4 x 0.6 ->
    0.8 x 0.6 sqrt 5; centre (-0.3, 1.3, 0.2)."""
    img, light = render(session, floor_scene(TILTED, TILTED_PARENT))
    n = np.array([0, -3, 1]) / math.sqrt(10)
    up = np.array([0, 1, 3]) / math.sqrt(10)
    width = np.array([1.0, 0, 0])
    np.testing.assert_allclose(light.size, (0.8, 0.6 * math.sqrt(5)), rtol=1e-12)
    np.testing.assert_allclose(light.position, (-0.3, 1.3, 0.2), atol=1e-12)
    np.testing.assert_allclose(light.direction, n, atol=1e-12)
    np.testing.assert_allclose(light.up, up, atol=1e-12)
    assert np.allclose(np.cross(up, n), width)  # (width, up, n) right-handed, as conventions.md says
    c, hw, hh = np.array([-0.3, 1.3, 0.2]), 0.4, 0.3 * math.sqrt(5)
    corners = np.array(
        [c + sx * hw * width + sy * hh * up for sx, sy in ((-1, -1), (1, -1), (1, 1), (-1, 1))]
    )
    assert corners[:, 1].min() > 1.0  # the whole light is above the floor: no horizon to cut
    P = world_points()
    assert np.all((P - c) @ n > 0)  # and every floor point is in front of it
    psa = polygon_irradiance(P, corners)
    expected = ALBEDO * RADIANCE * psa[..., None]
    # Measured on llvmpipe: 1.3e-6 at most (the largest value 0.37); tolerance 3x.
    np.testing.assert_allclose(img, expected, rtol=0, atol=4e-6)
