"""Comparing renders with the exact reference, with two stated tolerances, and keeping the evidence."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

FAILURES = Path(__file__).parent / "_failures"
STEP = 1 / 255  # one 8-bit step, the unit every tolerance here is stated in


@dataclass
class Diff:
    rmse: float  # over the compared pixels, linear RGB
    max: float
    frac_over: float  # fraction of compared pixels off by more than the per-pixel tolerance
    pixels: int

    def __str__(self) -> str:
        return (
            f"rmse {self.rmse / STEP:.3f} steps, max {self.max / STEP:.2f} steps, "
            f"{self.frac_over:.4%} of {self.pixels} px over tolerance"
        )


def covered(gl: np.ndarray, ref_mask: np.ndarray, erode: int = 1) -> np.ndarray:
    """Pixels both renders cover, less ``erode`` pixels at the silhouette (where a tessellated
    outline and the exact one differ by construction)."""
    from scipy.ndimage import binary_erosion

    both = (gl[..., 3] > 0) & ref_mask
    return binary_erosion(both, iterations=erode) if erode else both


def diff(actual: np.ndarray, expected: np.ndarray, mask: np.ndarray, pixel_tol: float = STEP) -> Diff:
    e = np.abs(actual[..., :3][mask].astype(np.float64) - expected[..., :3][mask].astype(np.float64))
    if e.size == 0:
        raise AssertionError("no pixels to compare")
    return Diff(
        float(np.sqrt((e**2).mean())),
        float(e.max()),
        float((e.max(axis=1) > pixel_tol).mean()),
        int(mask.sum()),
    )


def save_failure(name: str, actual: np.ndarray, expected: np.ndarray) -> Path:
    """Write actual, expected and a difference heat map where a person can look at them."""
    from PIL import Image

    from lighthouse.output.encode import to_8bit

    FAILURES.mkdir(exist_ok=True)
    d = np.abs(actual[..., :3] - expected[..., :3]).max(axis=-1)
    heat = np.clip(d / max(float(d.max()), 1e-9), 0, 1)
    heat_rgba = np.stack([heat, heat * 0.3, 1 - heat, np.ones_like(heat)], -1)
    for suffix, img in (("actual", actual), ("expected", expected), ("diff", heat_rgba)):
        Image.fromarray(to_8bit(img, "srgb" if suffix != "diff" else "linear")).save(
            FAILURES / f"{name}.{suffix}.png"
        )
    return FAILURES / name


def _log_tolerance(name: str, d: Diff, rmse: float, frac: float, pixel_tol: float) -> None:
    """With TOLERANCE_LOG set (scripts/tolerances), one JSON line a comparison: what it measured
    against what it allows, so that bounds can be held near their measurements."""
    import os

    path = os.environ.get("TOLERANCE_LOG")
    if not path:
        return
    import json

    record = {
        "test": os.environ.get("PYTEST_CURRENT_TEST", "").rsplit(" ", 1)[0],
        "name": name,
        "rmse": d.rmse / STEP,
        "max": d.max / STEP,
        "frac": d.frac_over,
        "allowed_rmse": rmse / STEP,
        "allowed_frac": frac,
        "pixel_tol": pixel_tol / STEP,
    }
    with open(path, "a") as f:
        f.write(json.dumps(record) + "\n")


def assert_close(
    name: str, actual, expected, mask, rmse: float, frac: float, pixel_tol: float = STEP
) -> Diff:
    d = diff(actual, expected, mask, pixel_tol)
    _log_tolerance(name, d, rmse, frac, pixel_tol)
    if not (d.rmse <= rmse and d.frac_over <= frac):
        where = save_failure(name, actual, expected)
        raise AssertionError(
            f"{name}: {d} (allowed rmse {rmse / STEP:.3f} steps, {frac:.4%} over); images in {where}.*.png"
        )
    return d


def run_cli(*args: str) -> int:
    """``lighthouse ARGS`` in this process: its exit status."""
    from lighthouse.cli import main

    try:
        main(list(args))
    except SystemExit as exc:
        return exc.code if isinstance(exc.code, int) else 1
    return 0
