"""The maps of a mesh file's material beyond the albedo map, one table: what each reads from a
glTF material, how its texels are stored, its GLSL define, sampler and texture unit, and what it
does. Reading (gltf_read.py), the program's defines (shaders/features.py), the forward pass's
textures (frame/forward.py), the reference (exact/scene.py) and the docs derive from it; the GLSL
is glsl/lib/material_maps.glsl.

Drawn per fragment (per vertex at vertex precision, as the albedo map), in the forward pass: screen
space's geometry buffer has no room for them, so there they are listed as not drawn."""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class MapKind:
    name: str  # as --explain and the docs name it
    gltf: str  # the material's textureInfo key (a dotted path under the material)
    macro: str  # its #define: compiled only where a part has one
    uniform: str  # its sampler
    unit: int  # its texture unit in the forward pass (the pass's own use 0 to 2; shadows 7)
    srgb: bool  # colour, stored sRGB (the GPU decodes it), or data, stored linear
    what: str

    def info(self, material: dict) -> dict | None:
        """The material's textureInfo for this map, or None."""
        node = material
        for key in self.gltf.split("."):
            node = (node or {}).get(key)
        return node


TABLE: dict[str, MapKind] = {
    m.name: m
    for m in (
        MapKind(
            "occlusion", "occlusionTexture", "USE_OCCLUSION_MAP", "u_occlusion_map", 3, False,
            "R, linear: the ambient term times 1 + strength (R - 1) (glTF 3.9.4), the lights' unchanged",
        ),
        MapKind(
            "emissive", "emissiveTexture", "USE_EMISSIVE_MAP", "u_emissive_map", 4, True,
            "RGB, sRGB: times material.emissive (the emissiveFactor), added after lighting",
        ),
        MapKind(
            "metallic-roughness", "pbrMetallicRoughness.metallicRoughnessTexture", "USE_METAL_ROUGH_MAP",
            "u_metal_rough_map", 5, False,
            "B metalness, G roughness, linear: times material.metallic and roughness (the physical model's)",
        ),
    )
}  # fmt: skip
