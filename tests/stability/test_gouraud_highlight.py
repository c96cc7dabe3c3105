"""Gouraud (precision: vertex) loses a highlight that falls between vertices; per fragment recovers it.

Set-up: a directional light aimed so that the exact Phong peak (R.V = 1) falls on the sphere at
theta 75, phi 15 degrees: the centre of a quad of the UV sphere at detail 6 (vertices every 30
degrees). With shininess 64 the specular of every vertex around it is small, and interpolating
vertex colours cannot make a peak that no vertex has. The point stays mid-quad at every detail
6 (2k + 1) (vertices every 30 / (2k + 1) degrees, and 75 / that = 2.5 (2k + 1) is never whole),
so the loss is measured where it is worst at each detail.

Measured on llvmpipe (160x160; reference peak 1.1261 = ks + kd albedo N.L at the peak):

    detail | vertex peak | fragment peak | vertex RMSE | fragment RMSE (8-bit steps)
    6      | 0.1484      | 1.1294        | 18.53       | 6.82
    18     | 0.2575      | 1.1302        | 14.88       | 0.56
    30     | 0.6004      | 1.1280        |  7.53       | 0.20
    54     | 0.9225      | 1.1268        |  2.33       | 0.06
"""

from __future__ import annotations

import itertools

import numpy as np
import pytest

from lighthouse.exact.scene import reference_image
from lighthouse.metrics import STEP, error_stats
from lighthouse.scene import resolve, scene_from_text

DETAILS = (6, 18, 30, 54)


def _light_direction() -> list[float]:
    """The direction a light must travel for R = V at the mid-quad point seen from the eye."""
    th, ph = np.radians(75.0), np.radians(15.0)
    n = np.array([np.sin(th) * np.sin(ph), np.cos(th), np.sin(th) * np.cos(ph)])  # sphere: P = N
    eye = np.array([0.0, 0.0, 4.0])
    v = (eye - n) / np.linalg.norm(eye - n)
    to_light = 2.0 * (n @ v) * n - v  # the mirror of V about N
    return [float(x) for x in -to_light]


SCENE = """
camera: {{position: [0, 0, 4], target: [0, 0, 0], fov: 40}}
lights: [{{type: directional, direction: [{d[0]:.12f}, {d[1]:.12f}, {d[2]:.12f}]}}]
objects: [{{mesh: sphere, detail: {detail}, material: {{color: [0.5, 0.5, 0.5], ka: 0, kd: 0.3, ks: 1, shininess: 64}}}}]
shading: {{model: phong, precision: {precision}}}
render: {{size: [160, 160], background: [0, 0, 0, 0]}}
"""


def _measure(session, detail: int, precision: str):
    scene = resolve(scene_from_text(SCENE.format(d=_light_direction(), detail=detail, precision=precision)))
    img = session.render(scene)
    ref = reference_image(scene)
    assert np.isfinite(img).all()
    stats = error_stats(img, ref.rgba, img[..., 3] > 0, ref.mask)
    return float(img[..., :3].max()), float(ref.rgba[..., :3].max()), stats


@pytest.fixture(scope="module")
def measured(session):
    return {(d, p): _measure(session, d, p) for d in DETAILS for p in ("vertex", "fragment")}


def test_the_exact_peak_is_a_full_highlight(measured):
    # The set-up works: the reference has R.V = 1 at the mid-quad point (ks = 1 plus the diffuse).
    _, ref_peak, _ = measured[(6, "fragment")]
    assert 1.12 < ref_peak < 1.135, ref_peak  # measured 1.1261 (README: 1.13)


def test_vertex_precision_loses_the_peak_between_vertices(measured):
    vertex_peak, ref_peak, _ = measured[(6, "vertex")]
    # Measured 0.148 of 1.126 (13%): the highlight is simply not there.
    assert vertex_peak < 0.2 * ref_peak, (vertex_peak, ref_peak)


def test_fragment_precision_recovers_the_peak(measured):
    """The guard: per fragment the renormalised interpolated normal passes through the exact
    bisector somewhere on the facet, so the peak is there at every detail. Tolerance 2 steps: the
    facet lies inside the sphere (other positions, hence other V and N.L beside the peak) and the
    pixel grid samples the peak differently; measured at most 1.03 steps (detail 18)."""
    for detail in DETAILS:
        peak, ref_peak, _ = measured[(detail, "fragment")]
        assert abs(peak - ref_peak) < 2 * STEP, (detail, peak, ref_peak)


def test_the_lost_highlight_shrinks_as_tessellation_rises(measured):
    losses = [measured[(d, "vertex")][1] - measured[(d, "vertex")][0] for d in DETAILS]
    # Measured 0.978, 0.869, 0.526, 0.204: falling, and still a fifth of the highlight at detail 54
    # (about 11 600 triangles), which is why per vertex keeps a large max error long after its RMSE.
    assert all(a > b for a, b in itertools.pairwise(losses)), losses
    assert losses[-1] > 0.1, losses
    rmse = [measured[(d, "vertex")][2].rmse_steps for d in DETAILS]
    assert all(a > 1.2 * b for a, b in itertools.pairwise(rmse)), rmse  # 18.5, 14.9, 7.5, 2.3


# README ("Where methods fail"): the vertex peak at 6, 30 and 54 bands, and the vertex RMSE from 6
# to 54 bands, as measured (the table above), asserted to their rounding and a little.
README_PEAKS = {6: 0.15, 30: 0.60, 54: 0.92}
README_RMSE = {6: 18.5, 54: 2.3}


def test_the_lost_highlight_is_the_measured_size(measured):
    for detail, peak in README_PEAKS.items():
        got = measured[(detail, "vertex")][0]
        assert abs(got - peak) < 0.01, (detail, got, peak)  # measured 0.1484, 0.6004, 0.9225
    for detail, rmse in README_RMSE.items():
        got = measured[(detail, "vertex")][2].rmse_steps
        assert abs(got - rmse) < 0.1, (detail, got, rmse)  # measured 18.53, 2.33


def test_vertex_error_exceeds_fragment_error_at_every_detail(measured):
    for detail in DETAILS:
        v, f = measured[(detail, "vertex")][2], measured[(detail, "fragment")][2]
        # Measured ratios 2.7 (detail 6), 26, 38, 37.
        assert v.rmse_steps > 2 * f.rmse_steps, (detail, v.rmse_steps, f.rmse_steps)
