"""The shading models, one table: what each compiles, how it lights, and which scene keys it reads.

Everything that depends on the model reads this table: ``scene/model.py`` (MODELS, RAMP_MODELS),
validation (a model-owned key written where the model does not read it is an error), the program
features, ``render --explain`` and comparisons (a cell leaves out the keys its model does not read).
The model-dependent keys are the ones in ``KEYS``; a model's ``reads`` is derived from its parts, so
the keys cannot drift from what the shader does (tests/scene/test_shading_models.py walks it).

This module imports nothing of the scene model: model.py derives its names from it.
"""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class Key:
    """A scene key some models read and others do not.

    ``owned``: it belongs to a family of models, so writing it where no model reads it is an error
    (it would be silently dropped). Shared keys describe the surface or the specular lobe for
    whichever model lights it; a scene may set them once for objects (or comparison cells) of
    several models, and a model that does not read one ignores it (tested: the render is the same).
    """

    path: str  # as --set writes it under an object or the scene: material.ks, shading.ramp
    owned: bool
    meaning: str


KEYS: dict[str, Key] = {
    k.path: k
    for k in (
        Key("material.ka", False, "ambient: k_a * albedo"),
        Key("material.kd", False, "diffuse weight of the Phong family"),
        Key("material.ks", False, "specular weight"),
        Key("material.shininess", False, "specular exponent alpha"),
        Key("material.metallic", False, "physical: 0 a dielectric (F0 = 0.04), 1 a metal (F0 = colour)"),
        Key("material.roughness", False, "physical: perceptual roughness r, GGX alpha = r^2"),
        Key("shading.blinn_exponent", False, "b in (N.H)^(b alpha)"),
        # The same image either way (tested), so it may stand in a scene whose models differ.
        Key("shading.cel_method", False, "how the ramp is looked up"),
        Key("shading.ramp", True, "the ramp over I'"),
        Key("shading.cel_specular", True, "the hard-edged specular band's threshold"),
        Key("shading.gooch", True, "the cool-to-warm colours and weights"),
        Key("shading.glsl", True, "the GLSL file defining custom_direct and custom_ambient"),
    )
}

BAND_SWITCH = "shading.cel_specular"
# GGX's alpha (roughness^2) at least this: at alpha 0 its lobe is a delta the pixels cannot sample
# (0/0 at N.H = 1). The GLSL (lib/physical.glsl) and the reference (exact/physical.py) both clamp.
ALPHA_MIN = 1e-3
CUSTOM_FILE = "shading.glsl"


@dataclass(frozen=True)
class ShadingModel:
    """One lighting model: its GLSL chunk (compiled under ``macro``) and the parts of its light."""

    name: str
    chunk: str  # the glsl/ file defining its RE_Direct and RE_Ambient
    ambient: bool = False  # adds k_a * albedo
    diffuse_kd: bool = False  # k_d * albedo * N.L (the Phong family)
    specular: str | None = None  # "phong", "blinn" or "band" (cel's, only with shading.cel_specular)
    ramp: bool = False  # I' re-mapped by shading.ramp
    gooch: bool = False  # cool-to-warm, shading.gooch
    # The user's own: shading.glsl's custom_direct and custom_ambient (lib/custom.glsl calls them),
    # which may read every material uniform, so every material key is read.
    custom: bool = False
    # glTF 2.0's metallic-roughness BRDF (its Appendix B): GGX lobes, material.metallic and roughness.
    physical: bool = False

    @property
    def macro(self) -> str:
        return "MODEL_" + self.name.upper().replace("-", "_")

    @property
    def reads(self) -> frozenset[str]:
        """Every model-dependent key (of KEYS) this model reads, some only under a condition."""
        keys = {"material.ka"} if self.ambient else set()
        keys |= {"material.metallic", "material.roughness"} if self.physical else set()
        keys |= {"material.kd"} if self.diffuse_kd else set()
        if self.specular is not None:
            keys |= {"material.ks", "material.shininess"}
        if self.specular in ("blinn", "band"):
            keys.add("shading.blinn_exponent")
        if self.specular == "band":
            keys.add(BAND_SWITCH)
        if self.ramp:
            keys |= {"shading.ramp", "shading.cel_method"}
        if self.gooch:
            keys.add("shading.gooch")
        if self.custom:
            keys |= {k for k in KEYS if k.startswith("material.")} | {"shading.blinn_exponent", CUSTOM_FILE}
        return frozenset(keys)

    def condition(self, key: str) -> str | None:
        """The key that must be set for ``key`` to be read: the band's parameters need the band."""
        if self.specular == "band" and key in ("material.ks", "material.shininess", "shading.blinn_exponent"):
            return BAND_SWITCH
        return None

    def has_specular(self, shading) -> bool:
        band = self.specular == "band" and shading.cel_specular is not None
        return self.specular in ("phong", "blinn") or band or self.physical

    def exponent(self, shading, material) -> float | None:
        """The specular exponent (phong: shininess; Blinn and the band: blinn_exponent * shininess;
        physical: the Blinn-Phong exponent of a GGX lobe as wide, 2 / alpha^2 - 2, Walter et al. 2007)."""
        if not self.has_specular(shading):
            return None
        if self.physical:
            alpha = max(material.roughness**2, ALPHA_MIN)
            return 2.0 / alpha**2 - 2.0
        return material.shininess * (1.0 if self.specular == "phong" else shading.blinn_exponent)


TABLE: dict[str, ShadingModel] = {
    m.name: m
    for m in (
        ShadingModel("lambert", "lib/lambert.glsl"),
        ShadingModel("half-lambert", "lib/half_lambert.glsl"),
        ShadingModel("phong", "lib/phong.glsl", ambient=True, diffuse_kd=True, specular="phong"),
        ShadingModel("blinn-phong", "lib/blinn_phong.glsl", ambient=True, diffuse_kd=True, specular="blinn"),
        ShadingModel("cel", "lib/cel.glsl", ambient=True, specular="band", ramp=True),
        ShadingModel("gooch", "lib/gooch.glsl", gooch=True),
        # Gooch et al. put highlights over the cool-to-warm blend; the band is cel's hard-edged one.
        ShadingModel("cel-gooch", "lib/gooch.glsl", specular="band", ramp=True, gooch=True),
        # glTF's metallic-roughness model: k_a * c_diff ambient, as the Phong family's k_a * albedo.
        ShadingModel("physical", "lib/physical.glsl", ambient=True, physical=True),
        # Yours: shading.glsl defines one light's contribution and the ambient term (README).
        ShadingModel("custom", "lib/custom.glsl", custom=True),
    )
}


def readers(key: str) -> tuple[str, ...]:
    """The models that read ``key``, in the table's order."""
    return tuple(name for name, m in TABLE.items() if key in m.reads)


def and_list(names) -> str:
    names = list(names)
    return names[0] if len(names) == 1 else ", ".join(names[:-1]) + " and " + names[-1]


def owned_shading_keys() -> tuple[str, ...]:
    """The owned keys' names under ``shading`` (ramp, cel_specular, gooch)."""
    return tuple(k.split(".", 1)[1] for k, key in KEYS.items() if key.owned and k.startswith("shading."))


def refusal(key: str, model: str) -> str | None:
    """Why an owned ``key`` written for ``model`` is an error, or None where the model reads it."""
    if not KEYS[key].owned or key in TABLE[model].reads:
        return None
    return f"applies to {and_list(readers(key))} shading, not {model}"
