"""How a map is read between and beyond its texels, two tables and the sampler made of them: WRAPS,
how coordinates outside [0, 1] read it (the scene's ``albedo_wrap`` names, a glTF sampler's wrapS
and wrapT, 3.8.4.1), and FILTERS, how the texels under a pixel are combined (a glTF sampler's
magFilter and minFilter: the OpenGL enums themselves). Validation (scene/model.py), the glTF
reader, the textures (gpu/textures.py), the programs' defines (shaders/features.py), the reference
(exact/textures.py) and the docs derive from them.

Mirrored repeat has no switch in moderngl's textures (repeat or clamp to edge), so the program
folds the coordinate into [0, 1] (lib/wrap.glsl) and the texture clamps: the same texels and
weights as GL_MIRRORED_REPEAT, whose texel beyond an edge is the edge's own (OpenGL 4.6, 8.14.2).
The filters are the texture's own state. A file's sampler that names none is read trilinear (glTF
leaves it to the implementation)."""

from __future__ import annotations

from dataclasses import dataclass
from typing import NamedTuple


@dataclass(frozen=True)
class Wrap:
    name: str  # as the scene and --explain name it
    gltf: int  # a glTF sampler's wrapS / wrapT
    gpu_repeat: bool  # the texture's own wrap on this axis: repeat, or clamp to edge
    mirrored: bool  # the program folds the coordinate first (lib/wrap.glsl)
    what: str


WRAPS: dict[str, Wrap] = {
    w.name: w
    for w in (
        Wrap("repeat", 10497, True, False, "the texture tiles: u and u + 1 read the same texel"),
        Wrap("clamp", 33071, False, False, "the edge texel continues past the edge"),
        Wrap("mirror", 33648, False, True, "the texture tiles, every other copy mirrored"),
    )
}
BY_GLTF = {w.gltf: w.name for w in WRAPS.values()}
NAMES = tuple(WRAPS)


@dataclass(frozen=True)
class Filter:
    name: str
    gl: int  # a glTF sampler's magFilter / minFilter, and the texture's filter: the same enum
    nearest: bool  # within a level, the texel nearest, else the bilinear blend of the four nearest
    levels: str | None  # between mip levels: None (the full resolution alone), nearest or linear


FILTERS: dict[str, Filter] = {
    f.name: f
    for f in (
        Filter("nearest", 9728, True, None),
        Filter("linear", 9729, False, None),
        Filter("nearest-mipmap-nearest", 9984, True, "nearest"),
        Filter("linear-mipmap-nearest", 9985, False, "nearest"),
        Filter("nearest-mipmap-linear", 9986, True, "linear"),
        Filter("linear-mipmap-linear", 9987, False, "linear"),
    )
}
FILTER_BY_GL = {f.gl: f.name for f in FILTERS.values()}
MAG_FILTERS = tuple(n for n, f in FILTERS.items() if f.levels is None)  # magnifying has no levels


class Sampler(NamedTuple):
    """A map's sampler: its wrap on (u, v), and its filters magnified and minified."""

    wrap: tuple[str, str] = ("repeat", "repeat")
    mag: str = "linear"
    min: str = "linear-mipmap-linear"

    @property
    def mipmapped(self) -> bool:
        return FILTERS[self.min].levels is not None


def axes(wrap) -> tuple[str, str]:
    """(u's, v's) of a wrap written as one name for both axes or as a pair, or of a Sampler."""
    if isinstance(wrap, Sampler):
        return wrap.wrap
    return (wrap, wrap) if isinstance(wrap, str) else (wrap[0], wrap[1])


def mirrored(wrap) -> tuple[bool, bool] | None:
    """Which axes the program folds, or None where neither is mirrored (the program unchanged)."""
    flags = tuple(WRAPS[a].mirrored for a in axes(wrap))
    return flags if any(flags) else None


def sampler(wrap, filters: tuple[str, str] | None = None) -> Sampler:
    """The Sampler of a wrap (one name, a pair) and (mag, min) filters (None: trilinear)."""
    return Sampler(axes(wrap), *(filters or ()))
