"""The disk light: a disk emitting from one side, integrated as a regular polygon of EDGES sides
(glsl/lights/disk.glsl; docs/conventions.md: the polygon's error)."""

from __future__ import annotations

from dataclasses import dataclass
from typing import ClassVar

import numpy as np

from lighthouse.scene.fields import Pos, doc
from lighthouse.scene.lights import world
from lighthouse.scene.lights.area import AreaSceneLight, AreaWorldLight, check_frame, frame
from lighthouse.scene.lights.entry import LightType

# The polygon a disk is integrated as (its record's edges; docs/conventions.md: its error).
EDGES = 32


class DiskLight(AreaSceneLight, tag="disk"):
    radius: doc(Pos, "radius of the disk, > 0") = 0.5


@dataclass(frozen=True, eq=False)
class DiskWorldLight(AreaWorldLight, kind="disk", texels=5):
    radius: float  # world radius (under a parent's scale: the geometric mean of the two axes')
    EDGES: ClassVar[int] = EDGES

    @classmethod
    def from_scene(cls, light, parent: np.ndarray | None) -> DiskWorldLight:
        n, up, sx, sy = frame(light, parent)
        return cls(
            world.radiance(light), world.point(light, parent), n, up, light.radius * float(np.sqrt(sx * sy))
        )

    def half_axes(self) -> tuple[float, float]:
        return self.radius, self.radius

    def span(self) -> tuple[str, float, str]:
        return "radius", 2 * self.radius, "its diameter"


TYPE = LightType(
    "disk",
    DiskLight,
    DiskWorldLight,
    macro="DISK",
    chunk="lights/disk.glsl",
    area=True,
    check=check_frame,
    example="{type: disk, position: [0, 3, 0], direction: [0, -1, 0], radius: 0.5}",
)
