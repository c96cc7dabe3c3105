"""What every world light has and the packing helpers the types share.

A world light is a scene light in world space, frozen, with only its type's fields; its class
knows how a group of its kind is packed into the light texture (``texels``: the record that its
GLSL chunk reads, field by field). ``radiance`` is colour times intensity; ``direction`` is unit,
the way the light travels; ``attenuation`` is (constant, linear, quadratic) over world distances;
``range`` is the world distance where the window reaches 0, None for an unbounded light;
``shadow`` its shadow settings (keys.Shadow), None where it casts none."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import ClassVar

import numpy as np

from lighthouse import maths
from lighthouse.scene.geometry import normalize_rows


@dataclass(frozen=True, eq=False)
class WorldLight:
    """Each type provides its ``type`` (the scene's name), its ``TEXELS`` (the texels a light
    takes), ``from_scene(light, parent)`` and ``texels(group, world_to_space)``: (n, TEXELS, 4),
    light i's field f at [i, f] in the lighting space (gpu/lights.py lays them out field-major)."""

    type: ClassVar[str]
    TEXELS: ClassVar[int]

    radiance: np.ndarray
    shadow: object = field(default=None, kw_only=True)

    def __init_subclass__(cls, kind: str = "", texels: int = 0, **kwargs) -> None:
        super().__init_subclass__(**kwargs)
        if kind:
            cls.type, cls.TEXELS = kind, texels

    def limit_problem(self, parented: bool) -> tuple[str, str] | None:
        """(key, why) where the shaders cannot compute this light in float32 (area lights), else None."""
        return None


def radiance(light) -> np.ndarray:
    return np.array(light.color, dtype=np.float64) * light.intensity


def point(light, parent: np.ndarray | None) -> np.ndarray:
    p = np.array(light.position, dtype=np.float64)
    return p if parent is None else maths.transform_point(parent, p)


def direction(light, parent: np.ndarray | None) -> np.ndarray:
    d = np.array(light.direction, dtype=np.float64)
    return maths.normalize(d if parent is None else maths.transform_direction(parent, d))


def rows(m: np.ndarray, v: np.ndarray, w: float) -> np.ndarray:
    """(n, 3) points (w = 1) or directions (w = 0) through the 4x4 matrix ``m``."""
    out = v @ m[:3, :3].T
    if w:
        out = out + m[:3, 3]
        out = out / (v @ m[3, :3] + m[3, 3])[:, None]
    return out


def positioned(group: Sequence, world_to_space: np.ndarray, texels: int) -> np.ndarray:
    """The fields a point and a spot light share: (position, 1/range), (radiance, .), (attenuation, .);
    the spot's extra fields and the fourth components are left 0 for it to fill."""
    rec = np.zeros((len(group), texels, 4))
    rec[:, 0, :3] = rows(world_to_space, np.array([li.position for li in group]), 1.0)
    rec[:, 0, 3] = [0.0 if li.range is None else 1.0 / li.range for li in group]
    rec[:, 1, :3] = [li.radiance for li in group]
    rec[:, 2, :3] = [li.attenuation for li in group]
    return rec


def axes(group: Sequence, world_to_space: np.ndarray) -> np.ndarray:
    """The lights' directions carried into the lighting space, unit again (its scale may not be 1)."""
    return normalize_rows(rows(world_to_space, np.array([li.direction for li in group]), 0.0))


def zero_length(light, key: str) -> tuple[str, str] | None:
    """A vector key that must have a length (a direction, an up)."""
    if float(np.linalg.norm(np.asarray(getattr(light, key), dtype=np.float64))) == 0:
        return key, "must not be zero-length"
    return None
