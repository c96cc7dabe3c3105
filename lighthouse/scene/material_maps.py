"""The maps of a mesh file's material beyond the albedo map, one table: what each reads from a
glTF material, how its texels are stored, its GLSL define, sampler and texture unit, and what it
does. Reading (gltf_read.py), the program's defines (shaders/features.py), the forward pass's
textures (frame/forward.py), the reference (exact/scene.py) and the docs derive from it; the GLSL
is glsl/lib/material_maps.glsl, and the normal map's lib/fragment_surface.glsl.

A map that gives values (occlusion, emission, metal and roughness) is drawn per fragment (per vertex
at vertex precision, as the albedo map), in the forward pass: screen space's geometry buffer has no
room for them, so there they are listed as not drawn. The normal map changes the surface's normal,
which the geometry buffer stores: it is drawn per fragment and in screen space, and not at vertex or
face precision, where a texel-sized bump has no meaning (one normal a vertex or a face)."""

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
    normal: bool = False  # changes the normal (fragment_normal), not a value (read_material_maps)
    # Stored 16-bit (the same 8-bit values): llvmpipe filters 8-bit texels to an 8-bit result, and
    # a normal's x and y then err by up to 1/255 between texels, 1.1e-2 in a Phong highlight
    # (measured, tests/render/test_normal_maps.py); 16-bit ones are filtered in float, for twice
    # the memory and the same time (measured once: 42 ms a frame either way, 1024 x 1024 pixels of
    # a 1024 x 1024 map under Phong, llvmpipe on 2 busy cores).
    wide: bool = False

    @property
    def screen(self) -> bool:
        """Drawn in screen space: the geometry buffer keeps a normal, and no other map's value."""
        return self.normal

    @property
    def per_vertex(self) -> bool:
        """Drawn at vertex and face precision (read at the vertex, as the albedo map is there)."""
        return not self.normal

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
        MapKind(
            "normal", "normalTexture", "USE_NORMAL_MAP", "u_normal_map", 6, False,
            "RGB, linear: the tangent-space normal 2 RGB - 1, x and y times normalTexture.scale, in the "
            "frame of the file's TANGENT (or generated ones: scene/tangents.py)", normal=True, wide=True,
        ),
    )
}  # fmt: skip
