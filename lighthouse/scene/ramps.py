"""Cel ramps baked into one table that both cel methods read, so that they agree pixel for pixel.

The table has RAMP_SIZE = 1024 entries (a power of two): entry i holds the ramp's value for
I' in [i/1024, (i+1)/1024). The texture method fetches entry floor(I' * 1024); the branch method
tests I' >= edge for each band's first entry, edge = index / 1024. Multiplying and dividing by a
power of two is exact in floating point, so both pick the same band for every I'.
"""

from __future__ import annotations

import numpy as np

from lighthouse.output.encode import srgb_to_linear
from lighthouse.scene.model import Ramp

RAMP_SIZE = 1024
DEFAULT_STEPS = 4


def _x() -> np.ndarray:
    return np.arange(RAMP_SIZE) / RAMP_SIZE  # the start of each entry's interval


def ramp_table(ramp: Ramp, strip: np.ndarray | None = None) -> np.ndarray:
    """(RAMP_SIZE, 3) float32 linear values; ``strip`` is the image for ``ramp.image``, as read."""
    if ramp.image is not None:
        row = strip[strip.shape[0] // 2, :, :3].astype(np.float64) / 255.0
        index = np.minimum((_x() * row.shape[0]).astype(int), row.shape[0] - 1)  # nearest: no blending
        table = srgb_to_linear(row[index])
    elif ramp.stops is not None:
        xs = np.array([s[0] for s in ramp.stops])
        values = np.array([s[1] for s in ramp.stops])
        # Entry i takes the value of the last stop at or below its start; before the first, the first.
        k = np.clip(np.searchsorted(xs, _x() + 1e-12, side="right") - 1, 0, len(xs) - 1)
        table = np.repeat(values[k][:, None], 3, axis=1)
    else:
        n = ramp.steps or DEFAULT_STEPS
        band = np.minimum((_x() * n).astype(int), n - 1)
        table = np.repeat((band / max(n - 1, 1) if n > 1 else np.ones(RAMP_SIZE))[:, None], 3, axis=1)
    return np.ascontiguousarray(table, dtype=np.float32)


def ramp_bands(table: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(edges, values) of the runs of equal entries: what the branch method's if/else chain tests."""
    change = np.any(table[1:] != table[:-1], axis=1)
    starts = np.concatenate([[0], np.nonzero(change)[0] + 1])
    return (starts / RAMP_SIZE).astype(np.float32), table[starts]
