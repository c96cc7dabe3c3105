"""What the area lights (rect, disk) share: their keys, their world frame under a parent, their
record (glsl/lib/lights_pars.glsl's AreaLight) and the float32 bounds of what the shaders compute
over them (glsl/lib/area_lights.glsl, area_specular.glsl)."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import ClassVar

import numpy as np

from lighthouse import limits, maths
from lighthouse.scene.fields import Vec3, doc
from lighthouse.scene.lights import world
from lighthouse.scene.lights.keys import SceneLight


class AreaSceneLight(SceneLight):
    """A one-sided emitter of uniform radiance color * intensity over its area (docs/conventions.md:
    its diffuse is the exact irradiance of the shape, clipped to the surface's horizon)."""

    position: doc(Vec3, "centre of the emitter") = (0.0, 3.0, 0.0)
    direction: doc(Vec3, "normal of the emitting side (non-zero); the back emits nothing") = (0.0, -1.0, 0.0)
    up: doc(
        Vec3, "direction of the height edge (rect) or of the disk's second axis; not parallel to direction"
    ) = (0.0, 0.0, -1.0)


def check_frame(light) -> tuple[str, str] | None:
    """An area light's frame: a normal, and an up that gives the height edge a direction."""
    problem = world.zero_length(light, "direction") or world.zero_length(light, "up")
    if problem:
        return problem
    d, up = (np.asarray(v, dtype=np.float64) for v in (light.direction, light.up))
    if np.linalg.norm(np.cross(d, up)) <= 1e-6 * np.linalg.norm(d) * np.linalg.norm(up):
        return "up", "must not be parallel to direction (the light's normal)"
    return None


def frame(light, parent: np.ndarray | None) -> tuple[np.ndarray, np.ndarray, float, float]:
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


# The most the shaders multiply an area light's radiance by: a hemisphere's solid angle (the
# diffuse takes the light's projected solid angle, at most pi; the representative specular its solid
# angle capped at the lobe's, at most 2 pi). A white rect light of intensity 2e38 rendered NaN.
AREA_SOLID_ANGLE = 2 * np.pi


@dataclass(frozen=True, eq=False)
class AreaWorldLight(world.WorldLight):
    """Its record: (centre, edges), (radiance, 0), (normal, 0), (width half-axis, 0), (height
    half-axis, 0) in the lighting space. Each shape gives its ``EDGES`` (the polygon it is
    integrated as), ``half_axes()`` (the half-axes' world lengths) and ``span()`` (the key that
    sets its extent, the extent in world units, its name in words)."""

    position: np.ndarray
    direction: np.ndarray  # unit normal of the emitting side
    up: np.ndarray  # unit, perpendicular to direction: the height edge
    EDGES: ClassVar[int]

    def half_axes(self) -> tuple[float, float]:
        raise NotImplementedError

    def span(self) -> tuple[str, float, str]:
        raise NotImplementedError

    @classmethod
    def texels(cls, group: Sequence[AreaWorldLight], world_to_space: np.ndarray) -> np.ndarray:
        half = np.array([li.half_axes() for li in group])
        rec = np.zeros((len(group), cls.TEXELS, 4))
        rec[:, 0, :3] = world.rows(world_to_space, np.array([li.position for li in group]), 1.0)
        rec[:, 0, 3] = [li.EDGES for li in group]
        rec[:, 1, :3] = [li.radiance for li in group]
        rec[:, 2, :3] = world.axes(group, world_to_space)
        ups = np.array([li.up for li in group])
        widths = np.cross(ups, np.array([li.direction for li in group]))
        rec[:, 3, :3] = world.rows(world_to_space, widths * half[:, :1], 0.0)
        rec[:, 4, :3] = world.rows(world_to_space, ups * half[:, 1:], 0.0)
        return rec

    def limit_problem(self, parented: bool) -> tuple[str, str] | None:
        key, span, what = self.span()
        if not span <= limits.MAX_AREA_LIGHT_SIZE:
            under = " under its parent's scale" if parented else ""
            return key, (
                f"{what}{under} is {span:.3g} world units, over the limit of "
                f"{limits.MAX_AREA_LIGHT_SIZE:.0e}: "
                "the shaders square lengths across the light in float32"
            )
        if not np.all(np.abs(self.radiance) * AREA_SOLID_ANGLE <= limits.FLOAT32_MAX):
            return "intensity", (
                "colour times intensity times 2 pi (the hemisphere's solid angle the shaders multiply an "
                "area light's radiance by) is beyond float32's finite range"
            )
        return None
