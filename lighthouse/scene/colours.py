"""Colours as people write them (issue #25): ``'#rrggbb'`` read as an sRGB colour and carried to
the linear RGB every colour key holds, and a colour whose components look like 0-255 values
warned about (``--strict``: an error), before the model's own checks.

A colour key is one the model types as a colour: ``color`` (a material's, a light's, an outline's),
``cool`` and ``warm`` (Gooch) and ``render.background`` (which may carry alpha). The ``uniforms:``
mappings are the user's own names and values, never walked."""

from __future__ import annotations

import re
from typing import Any

from lighthouse.scene.source import Source, format_path

KEYS = ("color", "cool", "warm", "background")
WHAT = "a colour is [r, g, b] in linear RGB, each from 0 to 1, or '#rrggbb' (sRGB)"
_HEX = re.compile(r"#([0-9a-fA-F]{6})([0-9a-fA-F]{2})?")


def srgb_to_linear(c: float) -> float:
    """The sRGB transfer function's inverse (IEC 61966-2-1), as the PNG encode's is its forward."""
    return c / 12.92 if c <= 0.04045 else ((c + 0.055) / 1.055) ** 2.4


def _colour_values(data: Any, path: tuple = ()):
    """(path, the holder, its key) of every value at a colour key, the uniforms left out."""
    if isinstance(data, dict):
        for key, value in data.items():
            if key == "uniforms":
                continue
            if key in KEYS:
                yield (*path, key), data, key
            else:
                yield from _colour_values(value, (*path, key))
    elif isinstance(data, list):
        for i, value in enumerate(data):
            yield from _colour_values(value, (*path, i))


def read_hex(data: Any, src: Source) -> None:
    """Every ``'#rrggbb'`` (or ``'#rrggbbaa'`` for the background) at a colour key, in place, as its
    linear [r, g, b] (alpha as given); any other string there is an error saying what a colour is."""
    for path, holder, key in list(_colour_values(data)):
        if isinstance(holder[key], str):
            holder[key] = hex_colour(holder[key], key, src, path)


def hex_colour(value: str, key: str, src: Source, path: tuple) -> list[float]:
    """``'#rrggbb'`` written at colour key ``key`` as linear [r, g, b] (and alpha, for the
    background); any other string an error at ``path`` saying what a colour is. Also what an
    animated colour's keys are read by (lighthouse/scene/animation.py), so they ease in linear RGB."""
    m = _HEX.fullmatch(value.strip())
    if m is None or (m.group(2) and key != "background"):
        shown = value if len(value) <= 40 else value[:39] + "…"
        raise src.error(path, f"{shown!r} is not a colour: {WHAT}")
    rgb = [srgb_to_linear(int(m.group(1)[k : k + 2], 16) / 255) for k in (0, 2, 4)]
    return rgb + ([int(m.group(2), 16) / 255] if m.group(2) else [])


def looks_like_bytes(value: Any) -> bool:
    """[230, 77, 51]: whole numbers, one over 1, none over 255 (a light's colour of [2, 2, 2] is
    a brighter light, and is written so; 0-255 values are whole and mostly far above 1)."""
    if not isinstance(value, list) or not 3 <= len(value) <= 4:
        return False
    numbers = [v for v in value if isinstance(v, (int, float)) and not isinstance(v, bool)]
    if len(numbers) != len(value) or not all(float(v).is_integer() for v in numbers):
        return False
    return max(numbers) > 2 and max(numbers) <= 255


def byte_colour_warnings(data: Any, src: Source) -> list[str]:
    """A located warning for each colour whose components look like 0-255 values."""
    out = []
    for path, holder, key in _colour_values(data):
        value = holder[key]
        if looks_like_bytes(value):
            scaled = ", ".join(f"{v / 255:.3g}" for v in value[:3])
            hexed = "#" + "".join(f"{int(v):02x}" for v in value[:3])
            out.append(
                f"{src.where(path)}: {format_path(path)}: {value} looks like 0-255 values, but {WHAT}: "
                f"[{scaled}] is these values over 255 (linear), '{hexed}' the same numbers as sRGB"
            )
    return out
