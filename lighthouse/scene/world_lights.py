"""Lights in world space, one frozen type per scene light type with only that type's fields, each
knowing how a group of its kind is packed into the light texture (glsl/lib/lights_pars.glsl's
layout, mirrored here field by field; gpu/lights.py walks WORLD_LIGHTS in its order).

``radiance`` is colour times intensity; ``direction`` is unit, the way the light travels;
``attenuation`` is (constant, linear, quadratic) over world distances; ``range`` is the world
distance where the window reaches 0, None for an unbounded light."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import ClassVar

import numpy as np

from lighthouse import limits, maths
from lighthouse.scene.geometry import normalize_rows


def _radiance(light) -> np.ndarray:
    return np.array(light.color, dtype=np.float64) * light.intensity


def _point(light, parent: np.ndarray | None) -> np.ndarray:
    p = np.array(light.position, dtype=np.float64)
    return p if parent is None else maths.transform_point(parent, p)


def _direction(light, parent: np.ndarray | None) -> np.ndarray:
    d = np.array(light.direction, dtype=np.float64)
    return maths.normalize(d if parent is None else maths.transform_direction(parent, d))


def _rows(m: np.ndarray, v: np.ndarray, w: float) -> np.ndarray:
    """(n, 3) points (w = 1) or directions (w = 0) through the 4x4 matrix ``m``."""
    out = v @ m[:3, :3].T
    if w:
        out = out + m[:3, 3]
        out = out / (v @ m[3, :3] + m[3, 3])[:, None]
    return out


def _positioned(group: Sequence, world_to_space: np.ndarray, texels: int) -> np.ndarray:
    """The fields a point and a spot light share: (position, 1/range), (radiance, .), (attenuation, .);
    the spot's extra fields and the fourth components are left 0 for it to fill."""
    rec = np.zeros((len(group), texels, 4))
    rec[:, 0, :3] = _rows(world_to_space, np.array([li.position for li in group]), 1.0)
    rec[:, 0, 3] = [0.0 if li.range is None else 1.0 / li.range for li in group]
    rec[:, 1, :3] = [li.radiance for li in group]
    rec[:, 2, :3] = [li.attenuation for li in group]
    return rec


def _axes(group: Sequence, world_to_space: np.ndarray) -> np.ndarray:
    """The lights' directions carried into the lighting space, unit again (its scale may not be 1)."""
    return normalize_rows(_rows(world_to_space, np.array([li.direction for li in group]), 0.0))


@dataclass(frozen=True, eq=False)
class WorldLight:
    """What every world light has, radiance, and what each type provides: its ``type`` (the scene's
    name), its ``TEXELS`` (the texels a light takes), ``from_scene`` and ``texels(group,
    world_to_space)``: (n, TEXELS, 4), light i's field f at [i, f] in the lighting space (pack_lights
    lays the fields out field-major)."""

    type: ClassVar[str]
    TEXELS: ClassVar[int]

    radiance: np.ndarray

    def __init_subclass__(cls, kind: str, texels: int, **kwargs) -> None:
        super().__init_subclass__(**kwargs)
        cls.type, cls.TEXELS = kind, texels


# texels: lights_pars.glsl's POINT_TEXELS, DIR_TEXELS and SPOT_TEXELS.
@dataclass(frozen=True, eq=False)
class PointWorldLight(WorldLight, kind="point", texels=3):
    position: np.ndarray
    attenuation: tuple[float, float, float]
    range: float | None = None

    @classmethod
    def from_scene(cls, light, parent: np.ndarray | None) -> PointWorldLight:
        return cls(_radiance(light), _point(light, parent), tuple(light.attenuation), light.range)

    @classmethod
    def texels(cls, group: Sequence[PointWorldLight], world_to_space: np.ndarray) -> np.ndarray:
        return _positioned(group, world_to_space, cls.TEXELS)


@dataclass(frozen=True, eq=False)
class DirectionalWorldLight(WorldLight, kind="directional", texels=2):
    direction: np.ndarray

    @classmethod
    def from_scene(cls, light, parent: np.ndarray | None) -> DirectionalWorldLight:
        return cls(_radiance(light), _direction(light, parent))

    @classmethod
    def texels(cls, group: Sequence[DirectionalWorldLight], world_to_space: np.ndarray) -> np.ndarray:
        rec = np.zeros((len(group), cls.TEXELS, 4))
        rec[:, 0, :3] = _axes(group, world_to_space)
        rec[:, 1, :3] = [li.radiance for li in group]
        return rec


@dataclass(frozen=True, eq=False)
class SpotWorldLight(WorldLight, kind="spot", texels=4):
    position: np.ndarray
    direction: np.ndarray  # the cone's axis
    attenuation: tuple[float, float, float]
    inner: float  # half-angles, degrees: full light inside inner, none beyond outer
    outer: float
    range: float | None = None

    @classmethod
    def from_scene(cls, light, parent: np.ndarray | None) -> SpotWorldLight:
        return cls(
            _radiance(light),
            _point(light, parent),
            _direction(light, parent),
            tuple(light.attenuation),
            light.inner,
            light.outer,
            light.range,
        )

    @classmethod
    def texels(cls, group: Sequence[SpotWorldLight], world_to_space: np.ndarray) -> np.ndarray:
        rec = _positioned(group, world_to_space, cls.TEXELS)
        rec[:, 1, 3] = np.cos(np.radians([li.inner for li in group]))
        rec[:, 2, 3] = np.cos(np.radians([li.outer for li in group]))
        rec[:, 3, :3] = _axes(group, world_to_space)
        return rec


def _frame(light, parent: np.ndarray | None) -> tuple[np.ndarray, np.ndarray, float, float]:
    """An area light's world frame: unit normal, unit up perpendicular to it, and the parent's stretch
    of the width and height axes (1, 1 without a parent). The normal is the carried plane's (the
    cross product of the carried axes), so it stays perpendicular to the light's plane."""
    n = maths.normalize(np.array(light.direction, dtype=np.float64))
    up = np.array(light.up, dtype=np.float64)
    up = maths.normalize(up - np.dot(up, n) * n)
    if parent is None:
        return n, up, 1.0, 1.0
    x, y = maths.transform_direction(parent, np.cross(up, n)), maths.transform_direction(parent, up)
    n = maths.normalize(np.cross(x, y))
    return n, maths.normalize(y - np.dot(y, n) * n), float(np.linalg.norm(x)), float(np.linalg.norm(y))


def _area_texels(group: Sequence, world_to_space: np.ndarray, texels: int, half: np.ndarray) -> np.ndarray:
    """(centre, edges), (radiance, 0), (normal, 0), (width half-axis, 0), (height half-axis, 0) in the
    lighting space; ``half`` is (n, 2), the half-axes' world lengths (a disk's: its radius)."""
    rec = np.zeros((len(group), texels, 4))
    rec[:, 0, :3] = _rows(world_to_space, np.array([li.position for li in group]), 1.0)
    rec[:, 0, 3] = [li.EDGES for li in group]
    rec[:, 1, :3] = [li.radiance for li in group]
    rec[:, 2, :3] = _axes(group, world_to_space)
    ups = np.array([li.up for li in group])
    widths = np.cross(ups, np.array([li.direction for li in group]))
    rec[:, 3, :3] = _rows(world_to_space, widths * half[:, :1], 0.0)
    rec[:, 4, :3] = _rows(world_to_space, ups * half[:, 1:], 0.0)
    return rec


# lights_pars.glsl's DISK_EDGES: the polygon a disk is integrated as (docs/conventions.md: its error).
DISK_EDGES = 32


@dataclass(frozen=True, eq=False)
class RectWorldLight(WorldLight, kind="rect", texels=5):
    position: np.ndarray
    direction: np.ndarray  # unit normal of the emitting side
    up: np.ndarray  # unit, perpendicular to direction: the height edge
    size: tuple[float, float]  # world width and height
    EDGES: ClassVar[int] = 4

    @classmethod
    def from_scene(cls, light, parent: np.ndarray | None) -> RectWorldLight:
        n, up, sx, sy = _frame(light, parent)
        w, h = light.size
        return cls(_radiance(light), _point(light, parent), n, up, (w * sx, h * sy))

    @classmethod
    def texels(cls, group: Sequence[RectWorldLight], world_to_space: np.ndarray) -> np.ndarray:
        return _area_texels(group, world_to_space, cls.TEXELS, 0.5 * np.array([li.size for li in group]))


@dataclass(frozen=True, eq=False)
class DiskWorldLight(WorldLight, kind="disk", texels=5):
    position: np.ndarray
    direction: np.ndarray
    up: np.ndarray
    radius: float  # world radius (under a parent's scale: the geometric mean of the two axes')
    EDGES: ClassVar[int] = DISK_EDGES

    @classmethod
    def from_scene(cls, light, parent: np.ndarray | None) -> DiskWorldLight:
        n, up, sx, sy = _frame(light, parent)
        return cls(_radiance(light), _point(light, parent), n, up, light.radius * float(np.sqrt(sx * sy)))

    @classmethod
    def texels(cls, group: Sequence[DiskWorldLight], world_to_space: np.ndarray) -> np.ndarray:
        r = np.array([[li.radius, li.radius] for li in group])
        return _area_texels(group, world_to_space, cls.TEXELS, r)


# Keyed by the scene's light type names (model.LIGHT_TYPES), in the light texture's order: point,
# directional, spot, rect, disk. lights_pars.glsl counts the *_BASE offsets from it, so it must not
# change.
WORLD_LIGHTS: dict[str, type[WorldLight]] = {
    cls.type: cls
    for cls in (PointWorldLight, DirectionalWorldLight, SpotWorldLight, RectWorldLight, DiskWorldLight)
}


def world_light(light, parent: np.ndarray | None) -> WorldLight:
    """A scene light in world space, carried by its parent's world matrix where it has one."""
    return WORLD_LIGHTS[light.type].from_scene(light, parent)


# The most the shaders multiply an area light's radiance by: a hemisphere's solid angle (the
# diffuse takes the light's projected solid angle, at most pi; the representative specular its solid
# angle capped at the lobe's, at most 2 pi). A white rect light of intensity 2e38 rendered NaN.
AREA_SOLID_ANGLE = 2 * np.pi


def area_problem(light: WorldLight, parented: bool) -> tuple[str, str] | None:
    """(the scene light's key to blame, why) where an area light in world space is beyond what the
    shaders compute in float32 (glsl/lib/area_lights.glsl, area_specular.glsl), else None."""
    if isinstance(light, RectWorldLight):
        key, span, what = "size", max(light.size), "its longer side"
    elif isinstance(light, DiskWorldLight):
        key, span, what = "radius", 2 * light.radius, "its diameter"
    else:
        return None
    if not span <= limits.MAX_AREA_LIGHT_SIZE:
        under = " under its parent's scale" if parented else ""
        return key, (
            f"{what}{under} is {span:.3g} world units, over the limit of {limits.MAX_AREA_LIGHT_SIZE:.0e}: "
            "the shaders square lengths across the light in float32"
        )
    if not np.all(np.abs(light.radiance) * AREA_SOLID_ANGLE <= limits.FLOAT32_MAX):
        return "intensity", (
            "colour times intensity times 2 pi (the hemisphere's solid angle the shaders multiply an "
            "area light's radiance by) is beyond float32's finite range"
        )
    return None


def check_area_lights(scene_lights, placed: Sequence[WorldLight | None], src) -> None:
    """Raise ``src``'s located error for the first area light of ``placed`` (the world lights of
    ``scene_lights``, None where not yet placed) that the shaders cannot compute in float32."""
    for i, (light, world) in enumerate(zip(scene_lights, placed, strict=True)):
        problem = None if world is None else area_problem(world, light.parent is not None)
        if problem is not None:
            raise src.error(("lights", i, problem[0]), problem[1])
