"""Shadow-map filters, one table: validation, the shadow pass, ``--explain`` and the docs read it.

A filter decides how many depth texels a shadow lookup compares and how it averages them; the
shadow pass (frame/shadows.py) and glsl/lib/shadows.glsl take the kernel width from here (1 for
``none``). The defaults of ``lights[].shadow`` live here too, each with the measurement behind it
(README "Shadows"; tests/stability/test_shadow_*.py and bench/shadows.py measure them).

This module imports nothing of the scene model: model.py derives its names from it.
"""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class Filter:
    name: str
    kernel: bool  # whether shadow.kernel applies (else one texel)
    meaning: str


TABLE: dict[str, Filter] = {
    f.name: f
    for f in (
        Filter("none", False, "one texel compared: a hard edge, stair-stepped at the map's texels"),
        Filter("pcf", True, "percentage-closer filtering: the mean of kernel x kernel texel comparisons"),
    )
}
NAMES = tuple(TABLE)

# Defaults, each chosen from the measurements (README "Shadows"):
DEFAULT_FILTER = "pcf"
DEFAULT_KERNEL = 3  # texels across: pcf 3 halves the edge's stair steps for about 1.1x the none's cost
# Texels a side: each light type's (scene/lights/: 2048 puts the edge within 0.1 px at 512x512).
# Biases in texels of the map at the receiver, so they hold at any scene scale and resolution.
DEFAULT_BIAS = 0.5  # constant depth offset
DEFAULT_SLOPE_BIAS = 1.0  # times tan(angle of the light to the normal), clamped at SLOPE_CLAMP
DEFAULT_NORMAL_OFFSET = 1.0  # the lookup moved along the normal
SLOPE_CLAMP = 10.0  # tan(84 degrees): grazing light would otherwise push the bias to infinity


def resolution(shadow, default: int) -> int:
    """A light's map resolution: its shadow.resolution, else its type's default."""
    return shadow.resolution if shadow.resolution is not None else default


def kernel_width(filter_name: str, kernel: int) -> int:
    """The texels across a lookup compares: the kernel for pcf, 1 for none."""
    return kernel if TABLE[filter_name].kernel else 1
