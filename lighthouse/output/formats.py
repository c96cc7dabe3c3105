"""The output formats, one table: each format's name (as --format and render.format spell it) and
the suffixes that name it in a file name (the first is the one lighthouse adds). Every command's
--format choices, suffix checks and messages read it; the scene model's render.format, a stage
before output, spells the same names (a test holds them equal)."""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class Format:
    name: str
    suffixes: tuple[str, ...]  # lower case, with the dot; the first is added to a name without one

    @property
    def suffix(self) -> str:
        return self.suffixes[0]


FORMATS: dict[str, Format] = {f.name: f for f in (Format("png", (".png",)), Format("exr", (".exr",)))}
NAMES: tuple[str, ...] = tuple(FORMATS)


def format_of_suffix(suffix: str) -> str | None:
    """The format a file suffix names (case-insensitive: ``.PNG`` is png), or None."""
    return next((f.name for f in FORMATS.values() if suffix.lower() in f.suffixes), None)
