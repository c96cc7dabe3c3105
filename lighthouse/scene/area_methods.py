"""The area-light specular methods, one table (shading.area_method): validation, the program's
defines, the docs and the bench read it. Each method computes the specular of the Phong family
under a rect or disk light (glsl/lib/area_specular.glsl); the diffuse is exact whatever the method.
The measured cost and error of each are in the README ("Area lights") and bench/area_lights.py."""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class AreaMethod:
    name: str
    macro: str
    meaning: str
    samples: bool = False  # reads shading.area_samples


TABLE: dict[str, AreaMethod] = {
    m.name: m
    for m in (
        AreaMethod(
            "representative",
            "AREA_SPECULAR_REPRESENTATIVE",
            "Karis 2013: the light's point nearest the reflection ray, times its solid angle (capped "
            "at the lobe's)",
        ),
        AreaMethod(
            "sampled",
            "AREA_SPECULAR_SAMPLED",
            "area_samples point lights on a stratified grid over the area (the naive baseline)",
            samples=True,
        ),
    )
}
NAMES = tuple(TABLE)
