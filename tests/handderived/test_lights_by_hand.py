"""Every light type with a colour and an intensity other than 1, attenuation, the spot cone, and
each lighting model's formula, evaluated by hand on the floor (N = +Y, V = +Y: the orthographic
view direction) and compared pixel by pixel with the render.

The reference takes a light's radiance, position and direction from ``resolve.py``; these tests
take them from the YAML written here, so a light whose intensity or colour is lost, or whose
cone or attenuation is computed wrongly, fails whichever side it is wrong on."""

from __future__ import annotations

import math

import numpy as np
import pytest

from tests.handderived.floor import point_light, render_floor, unit, world_points

N = np.array([0.0, 1.0, 0.0])
V = np.array([0.0, 1.0, 0.0])
ALBEDO = np.array([0.8, 0.6, 1.0])
WHITE = "{color: [0.8, 0.6, 1.0], ka: 0, kd: 1, ks: 0}"
TOL = dict(rtol=2e-4, atol=2e-5)  # float32 shading: a few ulps, far below one 8-bit step (0.0039)


def smoothstep(e0, e1, x):
    t = np.clip((x - e0) / max(e1 - e0, 1e-6), 0.0, 1.0)
    return t * t * (3 - 2 * t)


def test_directional_light_colour_and_intensity(session):
    img = render_floor(
        session,
        "{type: directional, direction: [-1, -2, -0.5], color: [1, 0.5, 0.25], intensity: 0.6}",
        WHITE,
        "lambert",
    )
    NL = 2 / math.sqrt(1 + 4 + 0.25)
    expected = 0.6 * np.array([1, 0.5, 0.25]) * ALBEDO * NL
    np.testing.assert_allclose(img, np.broadcast_to(expected, img.shape), **TOL)


def test_point_light_colour_intensity_and_attenuation(session):
    img = render_floor(
        session,
        "{type: point, position: [0.3, 1.2, -0.4], color: [0.2, 1, 0.6], intensity: 1.7, attenuation: [0.5, 0.3, 0.8]}",
        WHITE,
        "lambert",
    )
    L, d = point_light([0.3, 1.2, -0.4], world_points())
    att = 1 / (0.5 + 0.3 * d + 0.8 * d**2)
    expected = 1.7 * np.array([0.2, 1, 0.6]) * ALBEDO * att * np.maximum(L @ N, 0)[..., None]
    np.testing.assert_allclose(img, expected, **TOL)
    assert img[..., 1].max() > 4 * img[..., 1].min()  # the falloff is in the image, not only in the maths


def test_spot_light_cone_colour_and_intensity(session):
    pos, axis = np.array([0.2, 1.5, 0.1]), unit([0.3, -1, 0.2])
    img = render_floor(
        session,
        "{type: spot, position: [0.2, 1.5, 0.1], direction: [0.3, -1, 0.2], inner: 25, outer: 45, "
        "color: [1, 0.8, 0.3], intensity: 2.5, attenuation: [1, 0, 0.4]}",
        WHITE,
        "lambert",
    )
    L, d = point_light(pos, world_points())
    cone = smoothstep(math.cos(math.radians(45)), math.cos(math.radians(25)), -L @ axis)
    expected = 2.5 * np.array([1, 0.8, 0.3]) * ALBEDO * (cone / (1 + 0.4 * d[..., 0] ** 2) * (L @ N))[..., None]
    np.testing.assert_allclose(img, expected, **TOL)
    assert (cone == 0).mean() > 0.3 and (cone == 1).mean() > 0.03  # outside, inside and the ramp all shown
    assert np.all(img[cone == 0] == 0.0)


def test_two_lights_add_under_half_lambert(session):
    img = render_floor(
        session,
        "{type: directional, direction: [1, -1, 0], color: [0.5, 0.2, 0.1], intensity: 0.7}, "
        "{type: point, position: [-0.5, 0.8, 0.5], color: [0.1, 0.4, 0.9], intensity: 0.9}",
        WHITE,
        "half-lambert",
    )
    L2, _ = point_light([-0.5, 0.8, 0.5], world_points())
    first = 0.7 * np.array([0.5, 0.2, 0.1]) * ALBEDO * (0.5 * (1 / math.sqrt(2)) + 0.5)
    second = 0.9 * np.array([0.1, 0.4, 0.9]) * ALBEDO * (0.5 * (L2 @ N) + 0.5)[..., None]
    np.testing.assert_allclose(img, first + second, **TOL)


def _phong_floor(session, model: str, shading: str = "") -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    img = render_floor(
        session,
        "{type: point, position: [0.4, 1.0, -0.3], color: [1, 0.9, 0.7], intensity: 1.3}",
        "{color: [0.8, 0.6, 1.0], ka: 0.15, kd: 0.6, ks: 0.5, shininess: 8}",
        model,
        shading,
    )
    L, _ = point_light([0.4, 1.0, -0.3], world_points())
    return img, L, (L @ N)[..., None]


def test_phong_formula(session):
    img, L, NL = _phong_floor(session, "phong")
    R = 2 * NL * N - L
    spec = np.maximum(R @ V, 0) ** 8
    expected = 0.15 * ALBEDO + 1.3 * np.array([1, 0.9, 0.7]) * (0.6 * ALBEDO * NL + 0.5 * spec[..., None])
    np.testing.assert_allclose(img, expected, rtol=1e-3, atol=5e-5)


@pytest.mark.parametrize(("shading", "b"), [("", 4.0), (", blinn_exponent: 2", 2.0)])
def test_blinn_phong_formula_and_its_default_exponent(session, shading, b):
    """(N.H)^(4 alpha) by default: the lecture's b = 4, not taken from the scene model's default."""
    img, L, NL = _phong_floor(session, "blinn-phong", shading)
    spec = (unit(L + V) @ N) ** (b * 8)
    expected = 0.15 * ALBEDO + 1.3 * np.array([1, 0.9, 0.7]) * (0.6 * ALBEDO * NL + 0.5 * spec[..., None])
    np.testing.assert_allclose(img, expected, rtol=1e-3, atol=5e-5)


def test_gooch_with_its_default_colours_and_weights(session):
    """Gooch 1998 with the paper's defaults (b = y = 0.4, alpha = 0.2, beta = 0.6, blue to yellow)
    and the lecture's re-serialised t = 0.5 I' + 0.25."""
    img = render_floor(session, "{type: point, position: [0.5, 0.7, 0.2], intensity: 0.8}", WHITE, "gooch")
    L, _ = point_light([0.5, 0.7, 0.2], world_points())
    t = (0.5 * (0.5 * (L @ N) + 0.5) + 0.25)[..., None]
    cool = 0.4 * np.array([0, 0, 1]) + 0.2 * ALBEDO
    warm = 0.4 * np.array([1, 1, 0]) + 0.6 * ALBEDO
    np.testing.assert_allclose(img, 0.8 * ((1 - t) * cool + t * warm), **TOL)


def test_shininess_zero_is_a_constant_specular_even_where_r_dot_v_is_negative(session):
    """x^0 = 1 for x >= 0, so Phong with alpha = 0 adds ks * radiance wherever N.L > 1e-5, also
    where R.V < 0 (clamped to 0): a light along the view direction puts R.V = 2 (N.V)^2 - 1 below 0
    on the outer ring of a sphere seen head on."""
    from lighthouse.scene import resolve, scene_from_text

    text = """
camera: {position: [0, 0, 5], target: [0, 0, 0], projection: orthographic, height: 2.5}
lights: [{type: directional, direction: [0, 0, -1], color: [1, 0.8, 0.6], intensity: 0.9}]
objects: [{mesh: sphere, detail: 64, material: {color: [1, 1, 1], ka: 0, kd: 0, ks: 0.5, shininess: 0}}]
shading: {model: phong}
render: {size: [96, 96], background: [0, 0, 0, 0]}
"""
    img = session.render(resolve(scene_from_text(text)))
    h = 96
    x = ((np.arange(h) + 0.5) / h * 2 - 1) * 1.25
    X, Y = np.meshgrid(x, -x)
    r2 = X**2 + Y**2
    nv = np.sqrt(np.clip(1 - r2, 0, None))  # N.V on the exact sphere, = N.L here
    ring = (r2 < 0.97) & (2 * nv**2 - 1 < -0.05)  # R.V < 0, clear of the silhouette
    inner = 2 * nv**2 - 1 > 0.05
    assert ring.sum() > 300 and inner.sum() > 300
    expected = 0.5 * 0.9 * np.array([1, 0.8, 0.6])
    np.testing.assert_allclose(img[..., :3][ring | inner], np.broadcast_to(expected, ((ring | inner).sum(), 3)), rtol=1e-4)


def test_attenuation_is_at_most_1e6(session):
    """1 / max(c + l d + q d^2, 1e-6): a light 5e-4 above a pixel's floor point with attenuation
    [0, 0, 1] lights that point with a million times its radiance, not 1 / d^2 = 4e6."""
    P = world_points()
    above = P[24, 32] + [0, 5e-4, 0]
    img = render_floor(
        session, f"{{type: point, position: {above.tolist()}, attenuation: [0, 0, 1], intensity: 0.5}}", WHITE, "lambert"
    )
    L, d = point_light(above, P)
    expected = 0.5 * ALBEDO * (np.maximum(L @ N, 0) / np.maximum(d[..., 0] ** 2, 1e-6))[..., None]
    np.testing.assert_allclose(img, expected, rtol=2e-4, atol=2e-5)
    np.testing.assert_allclose(img[24, 32], 0.5e6 * ALBEDO, rtol=1e-3)


def test_a_light_exactly_at_a_vertex_is_no_light_there(session):
    """Per vertex the lighting runs at the vertex's own position, so a light placed exactly on the
    plane's corner (1, 0, 1) has L = 0 there: half-Lambert gives 0 (not the 0.5 of a grazing light)
    at that corner, and 0.5 at the others, where the light lies in the plane (N.L = 0)."""
    from lighthouse.scene import resolve, scene_from_text

    text = """
camera: {position: [0, 4, 0], target: [0, 0, 0], up: [0, 0, -1], projection: orthographic, height: 4}
lights: [{type: point, position: [1, 0, 1]}]
objects: [{mesh: plane, detail: 1, material: {color: [1, 1, 1]}}]
shading: {model: half-lambert, precision: vertex}
render: {size: [64, 48], background: [0, 0, 0, 0]}
"""
    img = session.render(resolve(scene_from_text(text)))[..., 0]
    # Pixel centres nearest the corners (1, 0, 1) and (-1, 0, -1): 0.02 world units in from each.
    near, far = img[35, 43], img[12, 20]
    assert near < 0.05 and abs(far - 0.5) < 0.02, (near, far)
