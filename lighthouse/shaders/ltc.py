"""The linearly transformed cosines' tables (shading.area_method: ltc): fitted once by
scripts/ltc/fit.py (`make ltc`) and kept in lighthouse/data/ltc.npz, one table a specular lobe
(scene/area_methods.py lobe(): phong, blinn, ggx). Read lazily: only a scene with an ltc program
loads it. glsl/lib/area_specular.glsl reads the texture; the reference reads the same file itself
(exact/area_specular.py)."""

from __future__ import annotations

import functools
import json
from pathlib import Path

import numpy as np

PATH = Path(__file__).resolve().parent.parent / "data" / "ltc.npz"
LOBES = ("phong", "blinn", "ggx")


@functools.cache
def _tables() -> dict[str, np.ndarray]:
    with np.load(PATH) as z:
        return {k: z[k] for k in z.files}


def meta() -> dict:
    """The fit's settings and its measured error per lobe (scripts/ltc/fit.py)."""
    return json.loads(str(_tables()["meta"]))


def size() -> int:
    return int(meta()["size"])


def r_min(lobe: str) -> float:
    """The narrowest lobe width the table holds (its first row): narrower lobes read that row."""
    return float(_tables()[f"{lobe}_r"][0])


def defines(lobe: str) -> dict[str, str]:
    """LTC_SIZE and LTC_R_MIN of ``lobe``'s table (lib/area_specular.glsl)."""
    return {"LTC_SIZE": str(size()), "LTC_R_MIN": f"{r_min(lobe):.9g}"}


def texels(lobe: str) -> np.ndarray:
    """(2 N, N, 4) float32: the rows of M^-1's entries, then of the amplitudes (padded with 0),
    bottom row first, as the texture holds them (row = lobe width, column = sqrt(1 - N.V))."""
    t = _tables()
    n = size()
    matrix = t[f"{lobe}_matrix"]
    amplitude = np.concatenate([t[f"{lobe}_amplitude"], np.zeros((n, n, 2), np.float32)], axis=-1)
    return np.ascontiguousarray(np.concatenate([matrix, amplitude], axis=0), dtype=np.float32)
