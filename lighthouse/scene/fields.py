"""The scene model's building blocks: the struct base and the number types its keys are made of
(model.py and each light type's module, scene/lights/, build their keys from these)."""

from __future__ import annotations

from typing import Annotated

import msgspec
from msgspec import Meta

Num = Annotated[float, Meta(description="number")]
Pos = Annotated[float, Meta(gt=0)]
NonNeg = Annotated[float, Meta(ge=0)]
Unit = Annotated[float, Meta(ge=0, le=1)]
Vec3 = tuple[float, float, float]
# A colour: [r, g, b] in linear RGB, or '#rrggbb' in sRGB, which scene/colours.py turns into the
# list before the model reads it (the string is here for the schema and the key table).
Hex = Annotated[str, Meta(pattern=r"^#[0-9a-fA-F]{6}$")]
Color = tuple[NonNeg, NonNeg, NonNeg] | Hex


def doc(t, text: str):
    return Annotated[t, Meta(description=text)]


class Struct(msgspec.Struct, frozen=True, forbid_unknown_fields=True, kw_only=True):
    pass
