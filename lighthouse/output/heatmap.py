"""Difference heat maps for comparison sheets: a perceptually ordered ramp (black, purple, orange,
pale yellow, like 'inferno') and its scale bar."""

from __future__ import annotations

import numpy as np

_STOPS = np.array(
    [[0.0, 0.0, 0.02], [0.34, 0.06, 0.43], [0.73, 0.21, 0.33], [0.98, 0.55, 0.04], [0.99, 1.0, 0.64]]
)


def colormap(t: np.ndarray) -> np.ndarray:
    """Values in [0, 1] to 8-bit RGB along the ramp."""
    t = np.clip(np.nan_to_num(t), 0.0, 1.0) * (len(_STOPS) - 1)
    i = np.minimum(t.astype(int), len(_STOPS) - 2)
    f = (t - i)[..., None]
    rgb = _STOPS[i] * (1 - f) + _STOPS[i + 1] * f
    return np.round(rgb * 255).astype(np.uint8)


# The most two 8-bit values can differ by: a scale's end past it names differences no pixel has.
MAX_STEPS = 255.0


def nice_scale(max_value: float) -> float:
    """A round upper end for the scale (in 8-bit steps), at least one step, and never past the 255
    steps 8-bit values can differ by when the differences are within them (the scale read "500
    steps" for a difference of 300: issue #25); float images may differ by more."""
    if max_value <= 1.0:
        return 1.0
    magnitude = 10 ** np.floor(np.log10(max_value))
    ends = (float(m * magnitude) for m in (1, 2, 5, 10))
    nice = next(end for end in ends if max_value <= end)
    return min(nice, MAX_STEPS) if max_value <= MAX_STEPS else nice


def heatmap(diff_steps: np.ndarray, scale: float) -> np.ndarray:
    return colormap(np.asarray(diff_steps, np.float32) / scale)
