"""The configurations a bench run measures: the built-in suite on analytic primitives (where the
exact reference exists), or the methods a user's scenes use."""

from __future__ import annotations

import itertools
from dataclasses import asdict, dataclass

from lighthouse.scene.lights import DEFAULT, TABLE
from lighthouse.scene.model import BUILTIN_MODELS, PRECISIONS

# Each light type's example light, but the area types' (bench/area_lights.py charts those).
LIGHTS = {name: t.example for name, t in TABLE.items() if not t.area}
# icosphere subdivisions 0..7: 20 to 327 680 triangles
DETAILS = tuple(range(8))
SIZES = (256, 512)

BASE = """
name: bench
camera: {position: [0, 0, 3.5], target: [0, 0, 0], fov: 45}
lights: [LIGHT]
objects:
  - {mesh: MESH, detail: DETAIL, material: {color: [0.8, 0.3, 0.2], ka: 0.1, kd: 0.7, ks: 0.5, shininess: 32}}
shading: {model: MODEL, precision: PRECISION}
render: {size: [SIZE, SIZE], background: [0, 0, 0, 0]}
"""


@dataclass(frozen=True)
class Config:
    model: str
    precision: str
    light: str
    mesh: str
    detail: int
    size: int

    def scene_text(self) -> str:
        return (
            BASE.replace("LIGHT", LIGHTS[self.light])
            .replace("MESH", self.mesh)
            .replace("DETAIL", str(self.detail))
            .replace("MODEL", self.model)
            .replace("PRECISION", self.precision)
            .replace("SIZE", str(self.size))
        )

    def label(self) -> str:
        return f"{self.model}/{self.precision}/d{self.detail}"

    def as_dict(self) -> dict:
        return asdict(self)


def builtin_suite(quick: bool = False) -> list[Config]:
    """Every model x precision x tessellation x light type x size (quick: a small subset)."""
    if quick:
        models, lights, details, sizes = ("lambert", "blinn-phong"), (DEFAULT.name,), (1, 3, 5), (128,)
    else:
        models, lights, details, sizes = BUILTIN_MODELS, tuple(LIGHTS), DETAILS, SIZES
    return [
        Config(m, p, li, "icosphere", d, s)
        for s, li, m, p, d in itertools.product(sizes, lights, models, PRECISIONS, details)
    ]
