"""A point light on a surface, and inside a sphere: finite, and no light where N.L <= 0.

Exactly, a light inside a closed sphere sees only the inside: N.L < 0 at every visible point, so
Lambert is 0 and Phong / Blinn-Phong are the ambient term alone, at every precision (guard: no
diffuse or specular where N.L <= 0). A light on the exact sphere gives N.L = -|c - P| / 2 < 0
everywhere too, but the tessellated sphere lies inside the exact one, so the light is outside
the facets around it: those are lit, by the mesh's own (correct) N.L. That is geometry, not a
leak through the guard, and it stays within about one facet of the light (measured below).

A light on a plane is N.L = 0 exactly; on the untransformed plane (y = 0 exactly in float) nothing
is lit. On a rotated plane float rounding makes N.L = +-1e-8 at random, and the specular, which
steps at N.L = 0 (to ks itself for shininess 0), lit a noise pattern until the terminator margin
(N.L > 1e-5) was added: a regression test now.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from lighthouse import maths
from lighthouse.exact.scene import reference_image
from lighthouse.metrics import STEP, error_stats
from lighthouse.scene import resolve, scene_from_text

ALBEDO = np.array([0.8, 0.3, 0.2])
AMBIENT = {"lambert": np.zeros(3), "phong": 0.1 * ALBEDO, "blinn-phong": 0.1 * ALBEDO}

SPHERE = """
camera: {{position: [0, 0.5, 3], target: [0, 0, 0], fov: 45}}
lights: [{{type: point, position: [{p[0]!r}, {p[1]!r}, {p[2]!r}], attenuation: {att}}}]
objects: [{{mesh: sphere, detail: {detail}, material: {{color: [0.8, 0.3, 0.2], ka: 0.1, kd: 0.7, ks: 0.5, shininess: {a}}}}}]
shading: {{model: {model}, precision: {precision}}}
render: {{size: [96, 96], background: [0, 0, 0, 0]}}
"""

PLANE = """
camera: {{position: [0.5, 3, 2], target: [0, 0, 0], fov: 45}}
lights: [{{type: point, position: [{p[0]!r}, {p[1]!r}, {p[2]!r}]}}]
objects: [{{mesh: plane, detail: 2, rotate: {rot}, material: {{color: [0.8, 0.3, 0.2], ka: 0.1, kd: 0.7, ks: 0.5, shininess: {a}}}}}]
shading: {{model: {model}, precision: {precision}}}
render: {{size: [96, 96], background: [0, 0, 0, 0]}}
"""

MODELS = ["lambert", "phong", "blinn-phong"]
PRECISIONS = ["face", "vertex", "fragment"]


def _render(session, text):
    scene = resolve(scene_from_text(text))
    img = session.render(scene)
    assert np.isfinite(img).all()  # finite first: every test here depends on it
    return img, reference_image(scene)


def _above_ambient(img, model):
    """Per pixel, how far the render is from the ambient term (0 where not covered)."""
    dev = np.abs(img[..., :3] - AMBIENT[model]).max(axis=-1)
    return np.where(img[..., 3] > 0, dev, 0.0)


@pytest.mark.parametrize("att", ["[1, 0, 0]", "[0, 0, 1]"])
@pytest.mark.parametrize("light", [(0.0, 0.0, 0.0), (0.3, 0.2, 0.4)])
@pytest.mark.parametrize("precision", PRECISIONS)
@pytest.mark.parametrize("model", MODELS)
def test_a_light_inside_a_sphere_lights_nothing(session, model, precision, light, att):
    # Tolerance 1e-6 (float32 rounding of the ambient term); measured at most 1.6e-7.
    img, _ = _render(
        session, SPHERE.format(p=light, att=att, detail=16, a=8, model=model, precision=precision)
    )
    assert (img[..., 3] > 0).mean() > 0.3
    assert _above_ambient(img, model).max() < 1e-6


@pytest.mark.parametrize("light", [(0.0, 0.0, 0.0), (0.3, 0.2, 0.4)])
def test_half_lambert_wraps_light_from_inside_exactly_as_the_reference(session, light):
    """Half-Lambert is 0.5 N.L + 0.5, lit by design where N.L < 0: not a leak, and it matches the
    reference (measured 0.00 / 0.07 steps RMSE / max at detail 64; allowed 0.25 / 1)."""
    img, ref = _render(
        session,
        SPHERE.format(p=light, att="[1, 0, 0]", detail=64, a=8, model="half-lambert", precision="fragment"),
    )
    stats = error_stats(img, ref.rgba, img[..., 3] > 0, ref.mask)
    assert stats.rmse_steps < 0.25 and stats.max_steps < 1.0, stats
    # Never negative: the serialized coefficient is clamped to [0, 1] (measured before the clamp: at
    # N.L = -1, light at the centre, 0.5 N.L + 0.5 rounded to -1.4e-7). Measured now: 0.
    assert img[..., :3][img[..., 3] > 0].min() >= 0.0


# A mesh vertex of the detail-16 UV sphere (theta 90, phi 0), and a point between vertices, both
# on the exact unit sphere and facing the camera.
ON_SPHERE = [(0.0, 0.0, 1.0), (0.5, 0.5, math.sqrt(0.5))]


@pytest.mark.parametrize("att", ["[1, 0, 0]", "[0, 0, 1]"])
@pytest.mark.parametrize("light", ON_SPHERE)
@pytest.mark.parametrize("precision", PRECISIONS)
@pytest.mark.parametrize("model", MODELS)
def test_a_light_on_a_sphere_lights_only_the_facets_around_it(session, model, precision, light, att):
    """Measured (96x96, detail 16, edge ~0.2): lit pixels lie within 0.13 of the light per fragment
    and 0.22 per face (whole facets), none per vertex (at the vertex light L = 0 there: no light;
    between vertices, N.L < 0 at every vertex). With attenuation [0, 0, 1] the radiance near the
    light is huge (up to 2.9e3) but finite. Allowed: within 0.3 (1.5 facet edges) of the light."""
    img, ref = _render(
        session, SPHERE.format(p=light, att=att, detail=16, a=8, model=model, precision=precision)
    )
    lit = (_above_ambient(img, model) > STEP) & ref.mask
    distance = np.linalg.norm(ref.position - np.array(light), axis=-1)
    assert not lit.any() or distance[lit].max() < 0.3, distance[lit].max()
    # Well away from the light the sphere is exactly unlit (the exact N.L is < 0 everywhere).
    far = (img[..., 3] > 0) & ref.mask & (distance > 0.3)
    assert far.sum() > 1000 and _above_ambient(img, model)[far].max() < 1e-6
    if light == (0.0, 0.0, 1.0) and precision == "vertex":
        assert not lit.any()  # the light sits on a vertex: L = 0 there, and N.L < 0 at the others


@pytest.mark.parametrize("light", [(0.3, 0.0, 0.2), (0.0, 0.0, 0.0)])
@pytest.mark.parametrize("a", [0, 8])
@pytest.mark.parametrize("precision", PRECISIONS)
@pytest.mark.parametrize("model", MODELS)
def test_a_light_in_the_plane_of_an_untransformed_plane_lights_nothing(session, model, precision, a, light):
    """N.L = 0 exactly (the plane's y is exactly 0 in float); measured at most 2.8e-8 above the
    ambient (the float32 rounding of the ambient term itself). At (0, 0, 0) the light is exactly on a vertex of the detail-2 plane: the vector to
    it is exactly 0 there, and only ``safe_normalize``'s zero-length guard keeps the per-vertex
    result from being NaN (0 * inversesqrt(0)); checked by hand with that guard removed: 2642 of
    the plane's 3519 pixels NaN per vertex with Phong and Blinn-Phong."""
    img, _ = _render(session, PLANE.format(p=light, rot="[0, 0, 0]", a=a, model=model, precision=precision))
    assert (img[..., 3] > 0).mean() > 0.2
    assert _above_ambient(img, model).max() < 1e-6


def _point_on_rotated_plane(rotate):
    m = maths.local_matrix((0.0, 0.0, 0.0), rotate, 1.0)
    return tuple(float(x) for x in (m @ np.array([0.3, 0.0, 0.2, 1.0]))[:3])


@pytest.mark.parametrize("a", [0, 8])
@pytest.mark.parametrize("precision", PRECISIONS)
@pytest.mark.parametrize("model", MODELS)
def test_a_light_in_the_plane_of_a_rotated_plane_lights_nothing(session, model, precision, a):
    """Rotated, the plane's points and normal are rounded: N.L = +-1e-8 at random instead of 0.
    The specular steps at N.L = 0 (to ks itself for shininess 0), so without a margin it lit a
    noise pattern: measured in this session before the guard, 3014 of the plane's pixels at the
    full ks = 0.5 (127 steps) per fragment, 3994 per vertex, 3268 per face (and the reference, in
    float64, 420). The guard: no direct light unless N.L > TERMINATOR_EPS = 1e-5
    (glsl/lib/common.glsl; exact/rays.py alike). Measured now: at most 2.8e-8 above the ambient
    for Phong and Blinn-Phong, 4.5e-7 for Lambert (continuous at N.L = 0, so harmless).
    Allowed: 1e-5 (0.003 of a step), and 1e-7 with a specular term."""
    rotate = (30.0, 20.0, 10.0)
    text = PLANE.format(
        p=_point_on_rotated_plane(rotate), rot=list(rotate), a=a, model=model, precision=precision
    )
    img, ref = _render(session, text)
    assert (img[..., 3] > 0).mean() > 0.2
    assert _above_ambient(img, model).max() < 1e-5
    if model != "lambert":  # the specular noise itself (README: now at most 1e-7)
        assert _above_ambient(img, model).max() < 1e-7
    ref_dev = np.abs(ref.rgba[..., :3] - AMBIENT[model]).max(axis=-1)[ref.mask]
    assert ref_dev.max() < 1e-5  # the reference has the same margin (measured 1.8e-9)
