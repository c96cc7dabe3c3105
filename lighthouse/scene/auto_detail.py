"""``detail: auto``: the lowest tessellation whose error, at the object's projected size in this
render and for its precision and specular exponent, stays under ``auto_tolerance`` (8-bit steps),
read from the table the bench measured (lighthouse/data/detail_table.json)."""

from __future__ import annotations

import json
import math
from dataclasses import dataclass
from functools import cache
from pathlib import Path

import numpy as np

TABLE_PATH = Path(__file__).resolve().parent.parent / "data" / "detail_table.json"
RADII = (16, 64, 256)  # projected radius buckets, pixels (the RMSE depends little on it)
EXPONENTS = (0, 32, 128, 512)  # effective specular exponent buckets (0: no specular term)
# The table was measured on one view (orthographic) with six lights, the worst kept; scenes still
# differ (perspective, the silhouette's share of a small object) by up to about 1.5x in
# tests/benchmark/test_bench.py, so auto aims under this share of the tolerance.
MARGIN = 0.6
SILHOUETTE_PX = 0.5  # and its outline within half a pixel of the exact one
MESH_DETAILS = {"icosphere": tuple(range(8)), "sphere": (4, 6, 8, 12, 16, 24, 32, 48, 64, 96, 128)}


@dataclass(frozen=True)
class AutoChoice:
    detail: int
    radius_px: float
    exponent: float
    expected_rmse: float  # from the table, in 8-bit steps
    note: str = ""


@cache
def table() -> dict | None:
    try:
        return json.loads(TABLE_PATH.read_text())
    except (OSError, ValueError):
        return None


def effective_exponent(shading, material) -> float:
    """The exponent of the specular term that sharpens the error, 0 without one."""
    if shading.model == "physical":  # its lobe's width from roughness (shading_models.exponent)
        from lighthouse.scene.shading_models import TABLE

        return TABLE["physical"].exponent(shading, material)
    if material.ks <= 0:
        return 0.0
    if shading.model == "phong":
        return material.shininess
    band = shading.model in ("cel", "cel-gooch") and shading.cel_specular is not None  # the cel band
    if shading.model == "blinn-phong" or band:
        return material.shininess * shading.blinn_exponent
    return 0.0


def projected_radius(matrix: np.ndarray, view, size: tuple[int, int], bound: float = 1.0) -> float:
    """Radius in pixels of the object's bounding sphere (``bound`` in object units) on screen."""
    r = bound * float(np.max(np.linalg.norm(matrix[:3, :3], axis=0)))
    cam = view.camera
    h = size[1]
    if cam.projection == "orthographic":
        return r / (view.height / 2) * h / 2
    d = float(np.linalg.norm(matrix[:3, 3] - view.position))
    angle = math.asin(min(r / d, 1.0)) if d > r else math.pi / 2
    return math.tan(angle) / math.tan(math.radians(cam.fov) / 2) * h / 2


def _bucket(value: float, buckets) -> int:
    return next((b for b in buckets if b >= value), buckets[-1])


def sagitta(mesh: str, detail: int) -> float:
    """How far the tessellated surface falls inside the unit sphere, at most (object units): the
    silhouette's error is this times the projected radius, in pixels."""
    from lighthouse.scene.geometry import face_normals
    from lighthouse.scene.primitives import PRIMITIVES

    m = PRIMITIVES[mesh].make(detail)
    planes = np.abs(np.sum(face_normals(m.positions, m.faces) * m.positions[m.faces[:, 0]], axis=1))
    return float(1.0 - planes.min())


def choose(
    mesh: str, precision: str, exponent: float, radius_px: float, tolerance: float
) -> AutoChoice | None:
    """The lowest detail under ``tolerance`` whose silhouette is also within SILHOUETTE_PX of the
    exact one; None where the table has no entry for ``mesh``."""
    t = table()
    if t is None or mesh not in t["entries"]:
        return None
    e, r = _bucket(exponent, EXPONENTS), _bucket(radius_px, RADII)
    errors = {int(d): v for d, v in t["entries"][mesh][precision][str(e)][str(r)].items()}
    sag = {int(d): v for d, v in t["sagitta"][mesh].items()}
    note = "" if radius_px <= RADII[-1] else f"larger than the table's {RADII[-1]} px: its largest size used"
    for d in sorted(errors):
        if errors[d] <= MARGIN * tolerance and sag[d] * radius_px <= SILHOUETTE_PX:
            return AutoChoice(d, radius_px, exponent, errors[d], note)
    d = max(errors)
    return AutoChoice(
        d,
        radius_px,
        exponent,
        errors[d],
        (note + "; " if note else "")
        + f"no tessellation reaches {tolerance:g} steps: the finest in the table",
    )
