"""Cel ramps band by band: the band value of I' = 0.5 N.L + 0.5 counted by hand for ``steps``,
``stops`` and an image strip, and the cel specular band's edge, on the floor.

A point light just above the floor gives I' from 1 (under it) down to about 0.5 far away, and
one just below gives the rest (the floor is two-sided: its normal faces the viewer, so N.L < 0);
between them every band shows. The ramp is baked into 1024 entries, so a pixel within a few
entries of a band's edge may round either way: those are left out, and counted."""

from __future__ import annotations

import numpy as np
import pytest
from PIL import Image

from tests.handderived.floor import point_light, render_floor, unit, world_points
from tests.handderived.hand import srgb_decode

N = V = np.array([0.0, 1.0, 0.0])
ALBEDO = np.array([0.9, 0.5, 0.3])
MATERIAL = "{color: [0.9, 0.5, 0.3], ka: 0.1, ks: 0.4, shininess: 16}"
RADIANCE = 1.2 * np.array([1.0, 0.9, 0.8])
LIGHTS = {
    "above": ([-1.5, 0.4, 0.0], "{{type: point, position: [-1.5, 0.4, 0], color: [1, 0.9, 0.8], intensity: 1.2}}"),
    "below": ([-1.5, -0.4, 0.0], "{{type: point, position: [-1.5, -0.4, 0], color: [1, 0.9, 0.8], intensity: 1.2}}"),
}
EDGE = 3 / 1024  # left out: pixels this close (in I') to a band edge


def serialized(side: str) -> np.ndarray:
    L, _ = point_light(LIGHTS[side][0], world_points())
    return 0.5 * (L @ N) + 0.5


def render_cel(session, side: str, ramp: str, shading: str = "") -> np.ndarray:
    return render_floor(session, LIGHTS[side][1].format(), MATERIAL, "cel", f", ramp: {ramp}{shading}")


def check(img: np.ndarray, band: np.ndarray, keep: np.ndarray) -> None:
    expected = 0.1 * ALBEDO + RADIANCE * ALBEDO * band[..., None]
    assert keep.mean() > 0.9  # nearly every pixel is checked
    np.testing.assert_allclose(img[keep], expected[keep], rtol=2e-4, atol=2e-5)


@pytest.mark.parametrize("side", ["above", "below"])
@pytest.mark.parametrize("n", [1, 2, 3, 4, 5, 7])
def test_steps_are_k_over_n_minus_1(session, side, n):
    i = serialized(side)
    band = np.minimum(np.floor(i * n), n - 1) / (n - 1) if n > 1 else np.ones_like(i)
    edges = np.arange(1, n) / n
    keep = np.all(np.abs(i[..., None] - edges) > EDGE, axis=-1) if n > 1 else np.ones(i.shape, bool)
    check(render_cel(session, side, f"{{steps: {n}}}"), band, keep)
    assert len(np.unique(band[keep])) >= (n + 1) // 2  # each side shows its half of the bands


def test_the_default_is_four_steps(session):
    i = serialized("above")
    keep = np.all(np.abs(i[..., None] - [0.25, 0.5, 0.75]) > EDGE, axis=-1)
    check(render_cel(session, "above", "{}"), np.minimum(np.floor(i * 4), 3) / 3, keep)


STOPS = [(0.2, 0.3), (0.45, 0.55), (0.5, 0.7), (0.75, 1.0)]


@pytest.mark.parametrize("side", ["above", "below"])
def test_stops_hold_each_value_from_its_x_up_and_the_first_below_it(session, side):
    i = serialized(side)
    xs = np.array([x for x, _ in STOPS])
    band = np.array([v for _, v in STOPS])[np.maximum(np.sum(i[..., None] >= xs, axis=-1) - 1, 0)]
    keep = np.all(np.abs(i[..., None] - xs) > EDGE, axis=-1)
    check(render_cel(session, side, "{stops: " + str([list(s) for s in STOPS]) + "}"), band, keep)


@pytest.mark.parametrize("side", ["above", "below"])
def test_an_image_ramp_reads_its_middle_row_nearest(session, tmp_path, side, monkeypatch):
    strip = np.array(
        [
            [[255, 0, 0]] * 5,  # rows other than the middle one must not be read
            [[10, 20, 30], [60, 90, 120], [128, 128, 128], [200, 150, 100], [250, 240, 230]],
            [[0, 255, 0]] * 5,
        ],
        dtype=np.uint8,
    )
    Image.fromarray(strip).save(tmp_path / "ramp.png")
    monkeypatch.chdir(tmp_path)
    img = render_cel(session, side, "{image: ramp.png}")
    i = serialized(side)
    colour = srgb_decode(strip[1].astype(np.float64))[np.minimum(np.floor(i * 5).astype(int), 4)]
    expected = 0.1 * ALBEDO + RADIANCE * ALBEDO * colour
    keep = np.all(np.abs(i[..., None] - np.arange(1, 5) / 5) > EDGE, axis=-1)
    np.testing.assert_allclose(img[keep], expected[keep], rtol=2e-4, atol=2e-5)


def test_cel_specular_band_edge_is_at_its_threshold(session):
    """A hard band of ks * radiance where (N.H)^(b alpha) >= threshold, b = 4 by default."""
    threshold = 0.5
    light = "{type: point, position: [0.3, 1.5, -0.2], color: [1, 0.9, 0.8], intensity: 1.2}"
    img = render_floor(session, light, MATERIAL, "cel", f", ramp: {{steps: 2}}, cel_specular: {threshold}")
    L, _ = point_light([0.3, 1.5, -0.2], world_points())
    spec = (unit(L + V) @ N) ** (4 * 16)
    i = 0.5 * (L @ N) + 0.5
    band = np.minimum(np.floor(i * 2), 1)
    expected = 0.1 * ALBEDO + RADIANCE * ALBEDO * band[..., None] + 0.4 * RADIANCE * (spec >= threshold)[..., None]
    keep = (np.abs(spec - threshold) > 0.02) & (np.abs(i - 0.5) > EDGE)
    on = keep & (spec >= threshold)
    assert on.sum() > 20 and (keep & (spec < threshold)).sum() > 20  # both sides of the edge are seen
    np.testing.assert_allclose(img[keep], expected[keep], rtol=2e-4, atol=2e-5)


@pytest.mark.parametrize("method", ["ramp", "branches"])
def test_i_prime_exactly_on_an_edge_takes_the_upper_band(session, method):
    """A light in the floor's plane gives N.L = 0 exactly, I' = 0.5 exactly: the first entry of
    the upper of two bands ("from each x up"), by either cel method."""
    img = render_floor(
        session, "{type: directional, direction: [1, 0, 0], intensity: 1.2, color: [1, 0.9, 0.8]}", MATERIAL, "cel",
        f", ramp: {{steps: 2}}, cel_method: {method}",
    )
    np.testing.assert_allclose(img, np.broadcast_to(0.1 * ALBEDO + RADIANCE * ALBEDO, img.shape), rtol=2e-4)


@pytest.mark.parametrize("method", ["ramp", "branches"])
def test_i_prime_of_one_reads_the_last_entry(session, method):
    """I' = 1 (the light straight above a pixel's floor point) is entry 1023, the table's last: a
    stop at 1023/1024 gives that entry alone its value."""
    above = world_points()[24, 32] + [0, 0.5, 0]
    light = f"{{type: point, position: {above.tolist()}, intensity: 1.2, color: [1, 0.9, 0.8]}}"
    img = render_floor(session, light, MATERIAL, "cel", f", ramp: {{stops: [[0, 0.2], [0.9990234375, 1.0]]}}, cel_method: {method}")
    np.testing.assert_allclose(img[24, 32], 0.1 * ALBEDO + RADIANCE * ALBEDO, rtol=2e-4)
    np.testing.assert_allclose(img[0, 0], 0.1 * ALBEDO + 0.2 * RADIANCE * ALBEDO * 1, rtol=2e-4)  # far: the first stop
