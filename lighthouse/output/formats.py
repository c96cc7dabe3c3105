"""The image formats, one table: each format's name (as --format and render.format spell it), the
suffixes that name it in a file name (the first is the one lighthouse adds), what it keeps, and
the functions that write and read it. Every command's --format choices, suffix checks and
messages, every write of an image (lighthouse/output/images.py, scene_image.py, sheet_file.py)
and every read of one for a comparison read this table; nothing else compares format names. The
scene model's render.format reads its names and words from here. Videos are the other kind of
output: lighthouse/output/video.py's table.

Importing it is cheap (no numpy): the command line and the scene model read it before anything
renders. The writer and readers are "module:function" names, imported when a file is written or read.

Adding a format: its entry here and its writer (and readers) in lighthouse/output/images.py.
"""

from __future__ import annotations

from dataclasses import dataclass
from importlib import import_module


@dataclass(frozen=True)
class Format:
    name: str
    suffixes: tuple[str, ...]  # lower case, with the dot; the first is added to a name without one
    floats: bool  # keeps the linear float render; else 8-bit pixels, encoded (a scene's on the GPU)
    settings: bool  # its metadata carries the scene that made it (the validated scene as JSON)
    # (data, path, text, render) -> None: data float (H, W, 4) where floats, else uint8 (H, W, 3|4)
    # pixels; text its metadata; render the scene's render settings (None: a sheet's, the defaults)
    writer: str
    reader: str  # path -> (H, W, 4) float32, linear RGBA
    text_reader: str  # path -> the metadata the writer's text became (header only, no pixels)
    web: bool = False  # a browser shows the file as it is (the live page sends its bytes)
    short: str = ""  # what it holds in a few words, for the key table (render.format)
    meaning: str = ""

    @property
    def suffix(self) -> str:
        return self.suffixes[0]

    def write(self, data, path, text: dict[str, str], render=None) -> None:
        _function(self.writer)(data, path, text, render)

    def read(self, path):
        return _function(self.reader)(path)

    def read_text(self, path) -> dict:
        return _function(self.text_reader)(path)


def _function(name: str):
    module, _, attr = name.partition(":")
    return getattr(import_module(module), attr)


FORMATS: dict[str, Format] = {
    f.name: f
    for f in (
        Format(
            "png",
            (".png",),
            floats=False,
            settings=True,
            writer="lighthouse.output.images:png_writer",
            reader="lighthouse.output.images:read_8bit",
            text_reader="lighthouse.output.images:png_text",
            web=True,
            short="8-bit",
            meaning="8-bit, sRGB-encoded by default, the scene in its text chunks",
        ),
        Format(
            "exr",
            (".exr",),
            floats=True,
            settings=False,
            writer="lighthouse.output.images:exr_writer",
            reader="lighthouse.output.images:read_exr_checked",
            text_reader="lighthouse.output.images:exr_text",
            short="float32 linear",
            meaning="float32 linear RGBA, ZIP-compressed",
        ),
    )
}
NAMES: tuple[str, ...] = tuple(FORMATS)
DEFAULT = "png"  # where neither the command line nor the scene names one (a sheet's, say)


def format_of_suffix(suffix: str) -> str | None:
    """The format a file suffix names (case-insensitive: ``.PNG`` is png), or None."""
    return next((f.name for f in FORMATS.values() if suffix.lower() in f.suffixes), None)


def keeps_floats(name: str) -> bool:
    """Whether format ``name`` keeps the float render (a sheet in it needs its cells' floats)."""
    return FORMATS[name].floats
