"""The metrics' silhouette ring is left out by a NumPy erosion (scipy is only a test dependency):
it must be scipy's default binary erosion exactly, checked here against scipy itself."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.ndimage import binary_erosion

from lighthouse.metrics import erode_mask


@pytest.mark.parametrize("iterations", [1, 2, 3])
def test_erode_mask_is_scipys_binary_erosion(iterations):
    rng = np.random.default_rng(7)
    for shape in ((1, 1), (5, 7), (40, 33)):
        for density in (0.5, 0.9, 1.0):
            mask = rng.random(shape) < density
            np.testing.assert_array_equal(erode_mask(mask, iterations), binary_erosion(mask, iterations=iterations))


def test_a_full_image_loses_its_border():
    m = erode_mask(np.ones((4, 5), bool))
    assert m.sum() == 2 * 3 and not m[0].any() and not m[:, 0].any()
