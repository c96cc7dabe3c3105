"""The point light: one position, radiating every way (glsl/lights/point.glsl)."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from lighthouse.scene.fields import Vec3, doc
from lighthouse.scene.lights import world
from lighthouse.scene.lights.entry import LightType, Shadowing
from lighthouse.scene.lights.keys import Attenuation, Range, SceneLight, ShadowKey, shadow_of


class PointLight(SceneLight, tag="point"):
    position: doc(Vec3, "light position") = (2.0, 2.0, 3.0)
    attenuation: Attenuation = (1.0, 0.0, 0.0)
    range: Range = None
    shadow: ShadowKey = False


@dataclass(frozen=True, eq=False)
class PointWorldLight(world.WorldLight, kind="point", texels=3):
    """Its record: (position, 1/range), (radiance, shadow slot), (attenuation, 0)."""

    position: np.ndarray
    attenuation: tuple[float, float, float]
    range: float | None = None

    @classmethod
    def from_scene(cls, light, parent: np.ndarray | None) -> PointWorldLight:
        return cls(
            world.radiance(light),
            world.point(light, parent),
            tuple(light.attenuation),
            light.range,
            shadow=shadow_of(light),
        )

    @classmethod
    def texels(cls, group: Sequence[PointWorldLight], world_to_space: np.ndarray) -> np.ndarray:
        return world.positioned(group, world_to_space, cls.TEXELS)


# A face of its cube at 1024 costs 6.7x the unshadowed frame against 16x at 2048, for IoU 0.992
# against 0.996 (README "Shadows").
TYPE = LightType(
    "point",
    PointLight,
    PointWorldLight,
    macro="POINT",
    chunk="lights/point.glsl",
    tiled=True,
    shadow=Shadowing(views=6, projection="cube", slot_field=1, resolution=1024),
    example="{type: point, position: [2, 2, 3]}",
)
