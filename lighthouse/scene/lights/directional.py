"""The directional light: parallel rays from infinitely far (glsl/lights/directional.glsl)."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from lighthouse.scene.fields import Vec3, doc
from lighthouse.scene.lights import world
from lighthouse.scene.lights.entry import LightType, Shadowing
from lighthouse.scene.lights.keys import SceneLight, ShadowKey, shadow_of


class DirectionalLight(SceneLight, tag="directional"):
    direction: doc(Vec3, "direction the light travels (non-zero)") = (-1.0, -1.0, -1.0)
    shadow: ShadowKey = False


@dataclass(frozen=True, eq=False)
class DirectionalWorldLight(world.WorldLight, kind="directional", texels=2):
    """Its record: (direction the light travels, shadow views), (radiance, shadow slot)."""

    direction: np.ndarray

    @classmethod
    def from_scene(cls, light, parent: np.ndarray | None) -> DirectionalWorldLight:
        return cls(world.radiance(light), world.direction(light, parent), shadow=shadow_of(light))

    @classmethod
    def texels(cls, group: Sequence[DirectionalWorldLight], world_to_space: np.ndarray) -> np.ndarray:
        rec = np.zeros((len(group), cls.TEXELS, 4))
        rec[:, 0, :3] = world.axes(group, world_to_space)
        rec[:, 1, :3] = [li.radiance for li in group]
        return rec


TYPE = LightType(
    "directional",
    DirectionalLight,
    DirectionalWorldLight,
    macro="DIR",
    chunk="lights/directional.glsl",
    shadow=Shadowing(views=1, projection="orthographic", slot_field=1, resolution=2048, count_field=0),
    check=lambda light: world.zero_length(light, "direction"),
    example="{type: directional, direction: [-1, -1, -1]}",
)
