"""The baked cel ramp (``scene/ramps.py``) entry by entry against values counted here: both cel
methods and the reference read this table, so only a test like this sees a wrong band."""

from __future__ import annotations

import numpy as np
import pytest

from lighthouse.scene.model import Ramp
from lighthouse.scene.ramps import RAMP_SIZE, ramp_bands, ramp_table
from tests.handderived.hand import srgb_decode


def test_the_table_is_1024_float32_rgb_entries():
    t = ramp_table(Ramp(steps=3))
    assert RAMP_SIZE == 1024 and t.shape == (1024, 3) and t.dtype == np.float32 and t.flags.c_contiguous


@pytest.mark.parametrize("n", [1, 2, 3, 4, 5, 7, 256])
def test_steps_band_by_band(n):
    t = ramp_table(Ramp(steps=n))[:, 0]
    for i in (0, 1, 255, 256, 511, 512, 767, 768, 1000, 1023):
        k = i * n // 1024  # entry i starts at i/1024, in band floor(i/1024 * n)
        assert t[i] == pytest.approx(k / (n - 1) if n > 1 else 1.0), (n, i)
    assert t[0] == (0.0 if n > 1 else 1.0) and t[1023] == 1.0  # 0 ... 1: the darkest band is black


def test_default_is_four_steps():
    np.testing.assert_array_equal(ramp_table(Ramp()), ramp_table(Ramp(steps=4)))
    assert sorted(set(ramp_table(Ramp())[:, 0].tolist())) == pytest.approx([0, 1 / 3, 2 / 3, 1])


def test_stops_band_by_band():
    t = ramp_table(Ramp(stops=[(0.2, 0.3), (0.5, 0.8), (0.9, 1.0)]))[:, 0]
    assert t[0] == pytest.approx(0.3)  # before the first stop: the first stop's value
    assert t[204] == pytest.approx(0.3) and t[205] == pytest.approx(0.3)  # 0.2 * 1024 = 204.8
    assert t[511] == pytest.approx(0.3) and t[512] == pytest.approx(0.8)  # 0.5 starts entry 512 exactly
    assert t[921] == pytest.approx(0.8) and t[922] == pytest.approx(1.0)  # 0.9 * 1024 = 921.6
    assert t[1023] == pytest.approx(1.0)
    one = ramp_table(Ramp(stops=[(0.0, 0.4)]))[:, 0]
    assert np.all(one == np.float32(0.4))


def test_image_strip_middle_row_nearest_srgb():
    strip = np.zeros((3, 3, 4), np.uint8)
    strip[0], strip[2] = 255, 255  # the rows around the middle one must not be read
    strip[1, :, :3] = [[0, 0, 0], [188, 188, 188], [255, 128, 10]]
    t = ramp_table(Ramp(image="ramp.png"), strip)
    mid = srgb_decode(np.float64(188))  # linear 0.5029
    # Three texels over 1024 entries: entry i reads texel floor(i/1024 * 3).
    for i, want in ((0, [0, 0, 0]), (341, [0, 0, 0]), (342, [mid] * 3), (682, [mid] * 3)):
        np.testing.assert_allclose(t[i], want, rtol=1e-5)
    np.testing.assert_allclose(t[1023], srgb_decode(np.array([255.0, 128.0, 10.0])), rtol=1e-5)
    assert t[683, 2] == pytest.approx(10 / 255 / 12.92, rel=1e-5)  # the last texel from 683 on


def test_bands_are_the_runs_of_equal_entries():
    edges, values = ramp_bands(ramp_table(Ramp(steps=4)))
    assert edges.dtype == np.float32 and values.dtype == np.float32
    np.testing.assert_array_equal(edges, [0, 0.25, 0.5, 0.75])
    np.testing.assert_allclose(values[:, 0], [0, 1 / 3, 2 / 3, 1], rtol=1e-6)
    edges, values = ramp_bands(ramp_table(Ramp(stops=[(0.0, 0.1), (0.2, 0.3), (0.5, 0.8)])))
    np.testing.assert_array_equal(edges, [0, 205 / 1024, 0.5])
    np.testing.assert_allclose(values[:, 0], [0.1, 0.3, 0.8], rtol=1e-6)


def test_image_strip_of_five_rows_reads_row_two():
    """The middle row of an odd strip is row h // 2: of five rows, the third (index 2)."""
    strip = np.zeros((5, 2, 3), np.uint8)
    strip[2] = [[0, 0, 0], [255, 255, 255]]
    strip[1] = strip[3] = [[255, 255, 255], [0, 0, 0]]  # its neighbours, the other way round
    t = ramp_table(Ramp(image="ramp.png"), strip)[:, 0]
    assert t[0] == 0.0 and t[511] == 0.0 and t[512] == pytest.approx(1.0) and t[1023] == pytest.approx(1.0)
