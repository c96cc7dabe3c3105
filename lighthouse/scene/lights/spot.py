"""The spot light: a point light limited to a cone, smoothly from the inner to the outer half-angle
(glsl/lights/spot.glsl)."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Annotated

import numpy as np
from msgspec import Meta

from lighthouse.scene.fields import Vec3, doc
from lighthouse.scene.lights import world
from lighthouse.scene.lights.entry import LightType, Shadowing
from lighthouse.scene.lights.keys import Attenuation, Range, SceneLight, ShadowKey, shadow_of


class SpotLight(SceneLight, tag="spot"):
    position: doc(Vec3, "light position") = (0.0, 3.0, 0.0)
    direction: doc(Vec3, "axis of the cone (non-zero)") = (0.0, -1.0, 0.0)
    inner: doc(Annotated[float, Meta(ge=0, lt=90)], "half-angle of full light, degrees, <= outer") = 15.0
    outer: doc(Annotated[float, Meta(gt=0, lt=90)], "half-angle where the light reaches 0, degrees") = 25.0
    attenuation: Attenuation = (1.0, 0.0, 0.0)
    range: Range = None
    shadow: ShadowKey = False


@dataclass(frozen=True, eq=False)
class SpotWorldLight(world.WorldLight, kind="spot", texels=4):
    """Its record: (position, 1/range), (radiance, cos inner), (attenuation, cos outer), (axis,
    shadow slot)."""

    position: np.ndarray
    direction: np.ndarray  # the cone's axis
    attenuation: tuple[float, float, float]
    inner: float  # half-angles, degrees: full light inside inner, none beyond outer
    outer: float
    range: float | None = None

    @classmethod
    def from_scene(cls, light, parent: np.ndarray | None) -> SpotWorldLight:
        return cls(
            world.radiance(light),
            world.point(light, parent),
            world.direction(light, parent),
            tuple(light.attenuation),
            light.inner,
            light.outer,
            light.range,
            shadow=shadow_of(light),
        )

    @classmethod
    def texels(cls, group: Sequence[SpotWorldLight], world_to_space: np.ndarray) -> np.ndarray:
        rec = world.positioned(group, world_to_space, cls.TEXELS)
        rec[:, 1, 3] = np.cos(np.radians([li.inner for li in group]))
        rec[:, 2, 3] = np.cos(np.radians([li.outer for li in group]))
        rec[:, 3, :3] = world.axes(group, world_to_space)
        return rec


def _check(light) -> tuple[str, str] | None:
    if light.inner > light.outer:
        return "inner", f"inner ({light.inner:g}) must not exceed outer ({light.outer:g})"
    return None


TYPE = LightType(
    "spot",
    SpotLight,
    SpotWorldLight,
    macro="SPOT",
    chunk="lights/spot.glsl",
    tiled=True,
    shadow=Shadowing(views=1, projection="cone", slot_field=3, resolution=2048),
    check=lambda light: world.zero_length(light, "direction") or _check(light),
    example="{type: spot, position: [2, 2, 3], direction: [-2, -2, -3], inner: 18, outer: 28}",
)
