"""The keys every scene light shares, and those several types share (a shadow map, attenuation and
range), for each type's module to build its scene struct from."""

from __future__ import annotations

from typing import Annotated, Literal

from msgspec import Meta

from lighthouse.scene import shadow_filters as sf
from lighthouse.scene.fields import Color, NonNeg, Pos, Struct, Unit, doc
from lighthouse.scene.shadow_cascades import DEFAULT_SPLIT, MAX_CASCADES


class SceneLight(Struct, tag_field="type"):
    color: doc(Color, "linear RGB colour, each 0 to 1 (or '#rrggbb', sRGB)") = (1.0, 1.0, 1.0)
    intensity: doc(NonNeg, "scales the colour") = 1.0
    parent: doc(str | None, "object whose world matrix carries the light") = None

    @property
    def type(self) -> str:
        """The tag (msgspec keeps it on the class, not as a field)."""
        return self.__struct_config__.tag


class Shadow(Struct):
    """A light's shadow map (frame/shadows.py): ``shadow: true`` is this with every default."""

    filter: doc(
        Literal[sf.NAMES], "none (one texel: a hard edge) or pcf (the mean of kernel x kernel comparisons)"
    ) = sf.DEFAULT_FILTER
    kernel: doc(Annotated[int, Meta(ge=1, le=9)], "pcf: texels across the kernel, odd, 1 to 9") = (
        sf.DEFAULT_KERNEL
    )
    resolution: doc(
        Annotated[int, Meta(ge=16, le=8192)] | None,
        "texels a side of the map (a point light: of each cube face); none: 2048, a point light's faces 1024",
    ) = None
    bias: doc(NonNeg, "constant depth bias, in texels of the map at the receiver (against acne)") = (
        sf.DEFAULT_BIAS
    )
    slope_bias: doc(
        NonNeg, "depth bias times tan(angle between the light and the normal), texels (clamped at 10)"
    ) = sf.DEFAULT_SLOPE_BIAS
    normal_offset: doc(NonNeg, "the lookup moved off the surface along its normal, texels") = (
        sf.DEFAULT_NORMAL_OFFSET
    )
    cascades: doc(
        Annotated[int, Meta(ge=1, le=MAX_CASCADES)] | Literal["auto"],
        "directional: maps over slices of the view's depth, finest nearest the eye, each of resolution^2 "
        "(1 to 4); auto: one a decade of the depth ratio the receivers in view span, so one for a scene "
        "seen whole",
    ) = "auto"
    cascade_split: doc(
        Unit, "directional cascades: where the slices split, 0 uniform in depth to 1 logarithmic"
    ) = DEFAULT_SPLIT


ShadowKey = doc(
    bool | Shadow,
    "cast shadows from a shadow map: true (the defaults) or {filter, kernel, resolution, bias, slope_bias, "
    "normal_offset, cascades, cascade_split}; false: none",
)
Attenuation = doc(tuple[NonNeg, NonNeg, NonNeg], "[constant, linear, quadratic]: 1 / (c + l d + q d^2)")
Range = doc(
    Pos | None,
    "world distance beyond which the light adds nothing: the attenuation times the window "
    "clamp(1 - (d/range)^4, 0, 1)^2; none: unbounded",
)


def shadow_of(light) -> Shadow | None:
    """A scene light's shadow settings, None where it casts none (``shadow: false``, or a type
    without the key)."""
    given = getattr(light, "shadow", False)
    if given is False:
        return None
    return Shadow() if given is True else given
