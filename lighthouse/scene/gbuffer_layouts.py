"""The geometry buffer's layouts, one table: what screen-space lighting stores per pixel, and how.

A deferred frame (``shading.space: screen``) writes, per pixel, what the light loop needs: the eye
normal, where the surface is (its eye depth, or the depth buffer read back through the inverse
projection) and its albedo with the object's index (whose material the lighting pass applies).
Each layout trades bytes per pixel against the error they put into the image; ``make bench``
measures both for every layout (bench/gbuffer.py, the README's chart) and ``auto`` is the cheapest
that stayed within one 8-bit step there. ``render.gbuffer`` (the scene key), the program defines
(glsl/lib/gbuffer_codec.glsl), the targets (gpu/targets.py) and the docs read this table.

This module imports nothing of the scene model: model.py derives its names from it.
"""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class Layout:
    name: str
    normal: tuple[int, str]  # (components, moderngl dtype) of attachment 0
    depth_buffer: bool  # position from the depth buffer (a 24-bit texture), not a linear target
    albedo_dtype: str  # attachment 1: (albedo, object index), 4 components
    octahedral: bool = False  # the normal folded onto two components (Cigolle et al. 2014)
    # N.L at or below which the stored surface is unlit (glsl/lib/common.glsl TERMINATOR_EPS): the
    # stored normal's precision. A light lying in a floor's plane has N.L = 0; with 1e-5, as the
    # forward pass has, an oct16 normal lit 10% of such a floor with a speckled specular (53 steps)
    # and a half-float one 1.4% (15 steps): 1e-4 and 1e-3 leave none (tests/render/test_screen_space.py).
    terminator: float = 1e-5
    meaning: str = ""

    @property
    def macro(self) -> str:
        return "GBUFFER_" + self.name.upper().replace("-", "_")

    @property
    def max_objects(self) -> int:
        """Object indices are stored as floats: exact to 2^11 in half floats, 2^24 in floats."""
        return 2048 if self.albedo_dtype == "f2" else 1 << 24

    @property
    def bytes_per_pixel(self) -> int:
        size = {"f4": 4, "f2": 2, "nu2": 2}
        depth = 4 if self.depth_buffer else 0
        return self.normal[0] * size[self.normal[1]] + 4 * size[self.albedo_dtype] + depth


TABLE: dict[str, Layout] = {
    lay.name: lay
    for lay in (
        Layout("f32", (4, "f4"), False, "f4", meaning="RGBA32F (normal, eye depth), RGBA32F (albedo, index)"),
        Layout(
            "f16",
            (4, "f2"),
            False,
            "f2",
            terminator=1e-3,
            meaning="RGBA16F (normal, eye depth), RGBA16F (albedo, index)",
        ),
        Layout(
            "f16-depth",
            (4, "f2"),
            True,
            "f2",
            terminator=1e-3,
            meaning="RGBA16F normal, position from the 24-bit depth buffer, RGBA16F (albedo, index)",
        ),
        Layout(
            "oct16-depth",
            (2, "nu2"),
            True,
            "f2",
            octahedral=True,
            terminator=1e-4,
            meaning="octahedral normal in RG16 (unorm), the depth buffer, RGBA16F (albedo, index)",
        ),
    )
}

# What ``auto`` picks: the cheapest layout within one step of the exact reference in the bench
# (bench/gbuffer.py prints the table; README "Screen space" has the measured figures).
SHIPPED = "oct16-depth"


def chosen(name: str, objects: int) -> Layout:
    """The layout a frame of ``objects`` screen-lit objects uses for ``render.gbuffer: name``:
    ``auto`` is the shipped layout, or f32 where there are more objects than half floats count."""
    if name != "auto":
        return TABLE[name]
    lay = TABLE[SHIPPED]
    return lay if objects <= lay.max_objects else TABLE["f32"]


NAMES = ("auto", *TABLE)
