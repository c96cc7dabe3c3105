"""How texture coordinates outside [0, 1] read a map, one table: the scene's ``albedo_wrap`` names,
a glTF sampler's wrapS and wrapT codes (3.8.4.1), the texture's own wrap on the GPU and what each
does. Validation (scene/model.py), the glTF reader, the textures (gpu/textures.py), the programs'
defines (shaders/features.py), the reference (exact/textures.py) and the docs derive from it.

Mirrored repeat has no switch in moderngl's textures (repeat or clamp to edge), so the program
folds the coordinate into [0, 1] (lib/wrap.glsl) and the texture clamps: the same texels and
weights as GL_MIRRORED_REPEAT, whose texel beyond an edge is the edge's own (OpenGL 4.6, 8.14.2)."""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class Wrap:
    name: str  # as the scene and --explain name it
    gltf: int  # a glTF sampler's wrapS / wrapT
    gpu_repeat: bool  # the texture's own wrap on this axis: repeat, or clamp to edge
    mirrored: bool  # the program folds the coordinate first (lib/wrap.glsl)
    what: str


TABLE: dict[str, Wrap] = {
    w.name: w
    for w in (
        Wrap("repeat", 10497, True, False, "the texture tiles: u and u + 1 read the same texel"),
        Wrap("clamp", 33071, False, False, "the edge texel continues past the edge"),
        Wrap("mirror", 33648, False, True, "the texture tiles, every other copy mirrored"),
    )
}
BY_GLTF = {w.gltf: w.name for w in TABLE.values()}
NAMES = tuple(TABLE)


def axes(wrap: str | tuple[str, str] | list[str]) -> tuple[str, str]:
    """(u's, v's) of a wrap written as one name for both axes or as a pair."""
    return (wrap, wrap) if isinstance(wrap, str) else (wrap[0], wrap[1])


def mirrored(wrap) -> tuple[bool, bool] | None:
    """Which axes the program folds, or None where neither is mirrored (the program unchanged)."""
    flags = tuple(TABLE[a].mirrored for a in axes(wrap))
    return flags if any(flags) else None


def shown(wrap) -> str:
    """One name, or 'u X, v Y' where the axes differ."""
    u, v = axes(wrap)
    return u if u == v else f"u {u}, v {v}"
