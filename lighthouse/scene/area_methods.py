"""The area-light specular methods, one table (shading.area_method): validation, the program's
defines, the docs and the bench read it. Each method computes the specular of the lobes it names
under a rect or disk light (glsl/lib/area_specular.glsl); the diffuse is exact whatever the method.
A model whose lobe a method does not name keeps the default: the light as one direction along its
vector irradiance (docs/area-lights.md). The measured cost and error of each are in
docs/area-lights.md and bench/area_lights.py."""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class AreaMethod:
    name: str
    macro: str
    meaning: str
    samples: bool = False  # reads shading.area_samples
    lobes: tuple[str, ...] = ("phong", "blinn")  # the specular lobes it computes (lobe() below)
    table: bool = False  # reads the fitted tables (lighthouse/data/ltc.npz: shaders/ltc.py)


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
        AreaMethod(
            "ltc",
            "AREA_SPECULAR_LTC",
            "Heitz et al. 2016's linearly transformed cosines: the lobe as a clamped cosine through a "
            "matrix fitted to it (scripts/ltc/fit.py), integrated over the polygon in closed form",
            lobes=("phong", "blinn", "ggx"),
            table=True,
        ),
    )
}
NAMES = tuple(TABLE)


def lobe(model) -> str | None:
    """The specular lobe of a shading model (scene/shading_models.py's entry): phong, blinn, ggx
    (the physical model's), or None."""
    if model.physical:
        return "ggx"
    return model.specular if model.specular in ("phong", "blinn") else None
