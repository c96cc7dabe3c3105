"""Light and view directions parallel: finite, and equal to the reference.

Light at the eye (L = V at every point): Phong's R.V = 2 (N.L)^2 - 1 and Blinn-Phong's H = L, the
well-conditioned case. Light straight behind the surface, opposite the viewer (L = -V, so L + V = 0
and Blinn-Phong's H = normalize(0)): guarded by ``safe_normalize`` (0, so N.H = 0, and 0^a = 0 for
a > 0, x^0 = 1 for a = 0), and reachable only where N.L > 0 while N.V < 0: a plane seen from
behind with ``two_sided: false``. An orthographic camera and a directional light make L + V = 0
at every pixel; a perspective camera and a point light at the one pixel whose ray goes through
the light.

Measured: light at the eye, per fragment, RMSE <= 0.071 and max 0.35 steps against the reference
(a detail-64 sphere); L + V = 0: 0.00 steps, every pixel the analytic value (to 1e-5).
"""

from __future__ import annotations

import numpy as np
import pytest

from lighthouse.exact.scene import reference_image
from lighthouse.metrics import STEP, error_stats
from lighthouse.scene import resolve, scene_from_text

ALBEDO = np.array([0.8, 0.3, 0.2])
KA, KD, KS = 0.1, 0.7, 0.5

AT_EYE = """
camera: {{position: {eye}, target: [0, 0, 0], fov: 40}}
lights: [{{type: point, position: {eye}}}]
objects: [{{mesh: sphere, detail: 64, material: {{color: [0.8, 0.3, 0.2], ka: 0.1, kd: 0.7, ks: 0.5, shininess: {a}}}}}]
shading: {{model: {model}, precision: {precision}}}
render: {{size: [96, 96], background: [0, 0, 0, 0]}}
"""

OPPOSITE = """
camera: {{position: {eye}, target: [0, 0, 0], up: {up}, projection: orthographic, height: 3}}
lights: [{{type: directional, direction: {eye}}}]
objects: [{{mesh: plane, rotate: {rot}, material: {{color: [0.8, 0.3, 0.2], ka: 0.1, kd: 0.7, ks: 0.5, shininess: {a}}}}}]
shading: {{model: {model}, precision: {precision}, two_sided: {two_sided}}}
render: {{size: [64, 64], background: [0, 0, 0, 0]}}
"""


def _render(session, text):
    scene = resolve(scene_from_text(text))
    img = session.render(scene)
    assert np.isfinite(img).all()
    return img, reference_image(scene)


@pytest.mark.parametrize("a", [0, 1, 32])
@pytest.mark.parametrize("model", ["phong", "blinn-phong"])
@pytest.mark.parametrize("eye", ["[0, 0, 4]", "[1.3, 2.1, 2.9]"])
def test_a_light_at_the_eye_matches_the_reference(session, eye, model, a):
    img, ref = _render(session, AT_EYE.format(eye=eye, model=model, a=a, precision="fragment"))
    stats = error_stats(img, ref.rgba, img[..., 3] > 0, ref.mask)
    # Tolerance 0.1 step RMSE, 1 step max (tessellation at detail 64); measured <= 0.071 / 0.35.
    assert stats.rmse_steps < 0.1 and stats.max_steps < 1.0, stats
    # The peak (R = V, H = N where N points at the eye) is where the reference has it.
    assert abs(float(img[..., 0].max()) - float(ref.rgba[..., 0].max())) < STEP
    if a <= 1:  # wide enough for a pixel to sit on it: the full ks (and kd, N.L = 1) there
        assert img[..., 0].max() > KA * ALBEDO[0] + KD * ALBEDO[0] + KS - 2 * STEP


@pytest.mark.parametrize("precision", ["face", "vertex"])
def test_a_light_at_the_eye_stays_finite_at_every_precision(session, precision):
    img, _ = _render(
        session, AT_EYE.format(eye="[1.3, 2.1, 2.9]", model="blinn-phong", a=32, precision=precision)
    )
    assert img[..., :3].max() > 0.5


# (eye = light direction, up, plane rotation): L = -normalize(direction) = -V exactly.
OPPOSITE_CASES = [
    ("[0, -3, 0]", "[0, 0, -1]", "[0, 0, 0]"),  # straight below, axis-aligned
    ("[1, -2, 0.5]", "[0, 0, 1]", "[0, 0, 0]"),  # oblique: L + V = 0 only up to rounding
    ("[1, -2, 0.5]", "[0, 0, 1]", "[20, 30, 10]"),  # and a rotated plane
]


@pytest.mark.parametrize("precision", ["face", "vertex", "fragment"])
@pytest.mark.parametrize("a", [0, 1, 32])
@pytest.mark.parametrize("model", ["phong", "blinn-phong"])
@pytest.mark.parametrize(("eye", "up", "rot"), OPPOSITE_CASES)
def test_light_opposite_the_view_gives_the_analytic_value(session, eye, up, rot, model, a, precision):
    """Seen from behind without two-sided lighting, the plane's N faces the light: N.L = N.(-V).
    The specular is Phong's (R.V)^a with R.V = -1, or Blinn-Phong's N.H with H = normalize(0) = 0:
    0 for a > 0, and 1 for a = 0 (x^0 = 1). So every pixel is ka + kd N.L times the albedo, plus
    ks where a = 0. Tolerance 1e-5 (float32), and the reference agrees (measured 0.00 steps)."""
    text = OPPOSITE.format(eye=eye, up=up, rot=rot, model=model, a=a, precision=precision, two_sided="false")
    img, ref = _render(session, text)
    scene = resolve(scene_from_text(text))
    n = scene.nodes[0].matrix[:3, :3] @ np.array([0.0, 1.0, 0.0])  # rotation only: still unit
    to_light = -scene.lights[0].direction  # = -V: the eye is along the direction the light travels
    nl = float(n @ to_light)
    assert nl > 0.3  # the set-up: lit from the far side
    expected = KA * ALBEDO + KD * ALBEDO * nl + (KS if a == 0 else 0.0)
    covered = img[..., 3] > 0
    assert covered.mean() > 0.2
    np.testing.assert_allclose(
        img[..., :3][covered], np.broadcast_to(expected, (covered.sum(), 3)), atol=1e-5
    )
    stats = error_stats(img, ref.rgba, covered, ref.mask)
    assert stats.max_steps < 0.5, stats


@pytest.mark.parametrize("model", ["phong", "blinn-phong"])
def test_two_sided_lighting_turns_the_same_view_dark(session, model):
    """With two-sided lighting (the default) the normal is flipped toward the viewer, N.L < 0,
    and only the ambient term remains: the case above is reachable only without it."""
    eye, up, rot = OPPOSITE_CASES[1]
    text = OPPOSITE.format(eye=eye, up=up, rot=rot, model=model, a=0, precision="fragment", two_sided="true")
    img, _ = _render(session, text)
    covered = img[..., 3] > 0
    np.testing.assert_allclose(
        img[..., :3][covered], np.broadcast_to(KA * ALBEDO, (covered.sum(), 3)), atol=1e-6
    )


@pytest.mark.parametrize("a", [0, 32])
@pytest.mark.parametrize("model", ["phong", "blinn-phong"])
def test_perspective_point_light_straight_behind_the_centre_pixel(session, model, a):
    """A 63x63 image has a pixel whose centre ray is the optical axis: through the plane's centre
    and on to a point light behind it, so L + V = 0 exactly there. Measured: that pixel and the
    rest match the reference within 0.1 step."""
    text = f"""
camera: {{position: [0, 0, -3], target: [0, 0, 0], fov: 40}}
lights: [{{type: point, position: [0, 0, 3]}}]
objects: [{{mesh: plane, rotate: [90, 0, 0], material: {{color: [0.8, 0.3, 0.2], ka: 0.1, kd: 0.7, ks: 0.5, shininess: {a}}}}}]
shading: {{model: {model}, two_sided: false}}
render: {{size: [63, 63], background: [0, 0, 0, 0]}}
"""
    img, ref = _render(session, text)
    assert img[31, 31, 3] == 1.0 and ref.mask[31, 31]
    np.testing.assert_allclose(ref.position[31, 31], 0.0, atol=1e-12)  # the set-up: the plane's centre
    stats = error_stats(img, ref.rgba, img[..., 3] > 0, ref.mask)
    assert stats.max_steps < 1.0, stats
    centre = KA * ALBEDO + KD * ALBEDO + (KS if a == 0 else 0.0)  # N.L = 1 at the centre
    np.testing.assert_allclose(img[31, 31, :3], centre, atol=1e-5)
