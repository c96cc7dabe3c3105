"""The rect light: a rectangle emitting from one side (glsl/lights/rect.glsl)."""

from __future__ import annotations

from dataclasses import dataclass
from typing import ClassVar

import numpy as np

from lighthouse.scene.fields import Pos, doc
from lighthouse.scene.lights import world
from lighthouse.scene.lights.area import AreaSceneLight, AreaWorldLight, check_frame, frame
from lighthouse.scene.lights.entry import LightType


class RectLight(AreaSceneLight, tag="rect"):
    size: doc(tuple[Pos, Pos], "[width, height], each > 0: width across up, height along up") = (1.0, 1.0)


@dataclass(frozen=True, eq=False)
class RectWorldLight(AreaWorldLight, kind="rect", texels=5):
    size: tuple[float, float]  # world width and height
    EDGES: ClassVar[int] = 4

    @classmethod
    def from_scene(cls, light, parent: np.ndarray | None) -> RectWorldLight:
        n, up, sx, sy = frame(light, parent)
        w, h = light.size
        return cls(world.radiance(light), world.point(light, parent), n, up, (w * sx, h * sy))

    def half_axes(self) -> tuple[float, float]:
        return 0.5 * self.size[0], 0.5 * self.size[1]

    def span(self) -> tuple[str, float, str]:
        return "size", max(self.size), "its longer side"


TYPE = LightType(
    "rect",
    RectLight,
    RectWorldLight,
    macro="RECT",
    chunk="lights/rect.glsl",
    area=True,
    check=check_frame,
    example="{type: rect, position: [0, 3, 0], direction: [0, -1, 0], size: [1, 1]}",
)
