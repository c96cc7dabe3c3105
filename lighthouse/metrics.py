"""Error of a render against another (the exact reference, or a baseline), in 8-bit steps.

One definition serves the comparison sheets and the bench: RMSE and max of the linear RGB
difference over the pixels both images cover, less a one-pixel ring at the silhouette (where a
tessellated outline and the exact one differ by construction), and the coverage mismatch apart.
Where asked (``--flip``), NVIDIA's FLIP beside them (flip_mean): a perceptual difference of the
images as the PNG shows them, from the optional flip-evaluator package.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass

import numpy as np

STEP = 1.0 / 255.0


@dataclass(frozen=True)
class ErrorStats:
    rmse_steps: float
    max_steps: float
    frac_over_step: float  # of compared pixels, off by more than one 8-bit step
    coverage_mismatch: float  # fraction of the image covered by one and not the other
    pixels: int
    flip: float | None = None  # LDR-FLIP's mean over the compared pixels, where asked (flip_mean)

    def as_dict(self) -> dict:
        return asdict(self)

    def short(self) -> str:
        flip = f"  flip {self.flip:.4f}" if self.flip is not None else ""
        return f"rmse {self.rmse_steps:.2f}  max {self.max_steps:.1f}{flip}"


def coverage(image: np.ndarray) -> np.ndarray:
    return image[..., 3] > 0


def erode_mask(mask: np.ndarray, iterations: int = 1) -> np.ndarray:
    """Binary erosion by the 4-neighbour cross, outside the image counting as empty: what
    scipy.ndimage.binary_erosion does by default, in NumPy (scipy is not a dependency)."""
    m = np.asarray(mask, dtype=bool)
    for _ in range(iterations):
        p = np.pad(m, 1, constant_values=False)
        m = m & p[:-2, 1:-1] & p[2:, 1:-1] & p[1:-1, :-2] & p[1:-1, 2:]
    return m


def error_stats(
    actual: np.ndarray,
    expected: np.ndarray,
    actual_mask: np.ndarray | None = None,
    expected_mask: np.ndarray | None = None,
    erode: int = 1,
    expected_objects: np.ndarray | None = None,
    flip: bool = False,
) -> ErrorStats:
    """Compare ``actual`` with ``expected`` (H, W, 4 linear) where both are covered; the masks come
    from alpha unless given (over an opaque background a render's alpha is not its coverage: pass
    Frame.coverage). With ``expected_objects`` (the reference's object index per pixel) the ring is
    left out at the silhouettes between objects too, not only against the background. ``flip``:
    FLIP's mean over the same pixels too (flip_mean)."""
    if actual.shape != expected.shape:
        raise ValueError(f"shapes differ: {actual.shape} and {expected.shape}")
    a_mask = coverage(actual) if actual_mask is None else actual_mask
    e_mask = coverage(expected) if expected_mask is None else expected_mask
    both = a_mask & e_mask
    if erode and both.any():
        if expected_objects is not None:
            inner = np.zeros_like(both)
            for k in np.unique(expected_objects[expected_objects >= 0]):
                inner |= erode_mask(both & (expected_objects == k), erode)
            eroded = inner
        else:
            eroded = erode_mask(both, erode)
        both = eroded if eroded.any() else both
    mismatch = float((a_mask ^ e_mask).mean())
    if not both.any():
        return ErrorStats(0.0, 0.0, 0.0, mismatch, 0, 0.0 if flip else None)
    d = np.abs(actual[..., :3][both].astype(np.float64) - expected[..., :3][both].astype(np.float64))
    return ErrorStats(
        float(np.sqrt((d**2).mean()) / STEP),
        float(d.max() / STEP),
        float((d.max(axis=1) > STEP).mean()),
        mismatch,
        int(both.sum()),
        flip_mean(actual, expected, both) if flip else None,
    )


FLIP_MISSING = (
    "FLIP needs NVIDIA's flip-evaluator package, which a plain install leaves out: "
    "pip install 'lighthouse-shader[flip]'"
)


def require_flip():
    """The flip-evaluator module, or the one-line error a plain install gets (compare and bench ask
    before anything renders)."""
    try:
        import flip_evaluator
    except ImportError:
        from lighthouse.errors import SceneError

        raise SceneError(FLIP_MISSING) from None
    return flip_evaluator


def flip_mean(actual: np.ndarray, expected: np.ndarray, mask: np.ndarray) -> float:
    """LDR-FLIP (Andersson et al. 2020; the flip-evaluator package) of ``actual`` against
    ``expected`` (H, W, 4 linear), both sRGB-encoded and clipped as a PNG holds them, averaged over
    ``mask``. Outside the mask the test image takes the reference's pixels, so what the mask leaves
    out adds nothing, though FLIP's filters still see the neighbourhood of each compared pixel.
    0 is identical; 1 the most different. About half a second at 512x512 on this machine, so it
    is asked for (``--flip``), not always computed."""
    flip_evaluator = require_flip()
    from lighthouse.output.encode import linear_to_srgb

    if not mask.any():
        return 0.0
    ref = linear_to_srgb(np.clip(expected[..., :3], 0.0, 1.0)).astype(np.float32)
    test = linear_to_srgb(np.clip(actual[..., :3], 0.0, 1.0)).astype(np.float32)
    test = np.where(mask[..., None], test, ref)
    error_map = flip_evaluator.evaluate(ref, test, "LDR", applyMagma=False)[0]
    per_pixel = error_map[..., 0] if error_map.ndim == 3 else error_map
    return float(per_pixel[mask].mean())


def difference(actual: np.ndarray, expected: np.ndarray) -> np.ndarray:
    """Per-pixel absolute difference (max over RGB), in 8-bit steps."""
    return (
        np.abs(actual[..., :3].astype(np.float64) - expected[..., :3].astype(np.float64)).max(axis=-1) / STEP
    )
