"""A directional light's cascades (shadow.cascades, shadow.cascade_split): how many, and where the
view's depth splits; the maps' fit is frame/cascades.py's.

``auto`` (the default) takes one cascade a decade of the depth ratio d1/d0 the receivers in view
span, at most MAX_CASCADES: one map for a scene seen as a whole (the ratio under 10), where more
would only cost (tests/stability/test_shadow_cascades.py measures both sides)."""

from __future__ import annotations

import math

MAX_CASCADES = 4
# lambda, between the uniform split (0) and the logarithmic (1): the shadows' IoU and acne were
# measured at 0.5, 0.75 and 0.9, 0.9 the best (tests/stability/test_shadow_cascades.py).
DEFAULT_SPLIT = 0.9
# Each cascade's texels a side where shadow.resolution is not written: three maps of 1024 shadowed
# the far floor better than one of 2048 (IoU 0.991 against 0.914) for 1.25 times its frame, where
# three of 2048 (0.995) took 2.8 times (tests/stability/test_shadow_cascades.py, docs/shadows.md).
CASCADE_RESOLUTION = 1024


def count(setting, d0: float, d1: float) -> int:
    """The cascades of a light: its shadow.cascades, or for auto one a decade of d1 / d0."""
    if setting != "auto":
        return int(setting)
    decades = math.log10(max(d1, 1e-12) / max(d0, 1e-12))
    return max(1, min(MAX_CASCADES, math.ceil(decades - 1e-9)))


def split_depths(d0: float, d1: float, n: int, lam: float) -> list[float]:
    """The n + 1 depths bounding n slices of [d0, d1] by the practical scheme (Zhang et al. 2006):
    d_i = lambda d0 (d1/d0)^(i/n) + (1 - lambda) (d0 + (d1 - d0) i/n)."""
    out = []
    for i in range(n + 1):
        f = i / n
        out.append(lam * d0 * (d1 / d0) ** f + (1.0 - lam) * (d0 + (d1 - d0) * f))
    return out
