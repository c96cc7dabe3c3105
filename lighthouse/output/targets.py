"""Where an image is written and in which format: the one rule that render, watch and compare
apply to ``-o`` and ``--format``.

- The format is --format, else the file suffix where it names one (``out.exr``), else the scene's
  ``render.format`` (compare: png). A suffix that names no format (``out.jpg``) is an error, and so
  is one that contradicts --format; a name without a suffix gets the format's.
- A folder (one that exists, a trailing slash, or several images to write) gets
  ``<name>.<format>`` for each name, the suffix always added: ``x.png.yaml`` gives ``x.png.png``.
- The target must be a regular file or not exist: the image is written to a temporary file beside
  it and renamed over it, which a device (``/dev/null``), a pipe or a folder cannot take.
"""

from __future__ import annotations

import stat
from dataclasses import dataclass, replace
from pathlib import Path

from lighthouse.errors import SceneError
from lighthouse.output.formats import FORMATS, NAMES, format_of_suffix

_KINDS = (
    (stat.S_ISDIR, "a folder"),
    (stat.S_ISCHR, "a character device"),
    (stat.S_ISBLK, "a block device"),
    (stat.S_ISFIFO, "a named pipe"),
    (stat.S_ISSOCK, "a socket"),
)


@dataclass(frozen=True)
class Target:
    """One image's destination: ``path`` itself, or (``append``) ``path`` with the format's suffix
    added once the format is known; ``fmt`` is the format once decided (by the command line, or
    read from the scene before rendering), None while the scene's render.format is to decide."""

    path: Path
    fmt: str | None = None
    append: bool = False

    def decided(self, fmt: str | None) -> Target:
        return self if self.fmt else replace(self, fmt=fmt)

    def final_path(self, scene_format: str) -> Path:
        """The path written, with ``scene_format`` where the command line left the format open."""
        fmt = self.fmt or scene_format
        return self.path.with_name(self.path.name + FORMATS[fmt].suffix) if self.append else self.path

    def final(self, scene_format: str) -> tuple[Path, str]:
        """The path written and its format; an error if that path cannot take a renamed file."""
        path = self.final_path(scene_format)
        check_replaceable(path)
        return path, self.fmt or scene_format


def check_replaceable(path: Path, shown: str | None = None) -> None:
    """An error naming what ``path`` is, unless it is a regular file (a link to one counts) or absent."""
    try:
        mode = path.stat().st_mode
    except (FileNotFoundError, NotADirectoryError):
        return
    if stat.S_ISREG(mode):
        return
    kind = next((k for test, k in _KINDS if test(mode)), "not a regular file")
    raise SceneError(
        f"{shown or path}: {kind}, not a regular file: an image is written to a new file and renamed over "
        "its target (give a file name)"
    )


def file_target(path: Path, fmt: str | None, option: str | None = "-o") -> Target:
    """``path`` as one image's file name: its suffix names the format, or is added (the format's)."""
    shown = f"{option} {path}" if option else str(path)
    check_replaceable(path, shown)
    if not path.suffix:
        return Target(path, fmt, append=True)
    named = format_of_suffix(path.suffix)
    if named is None:
        raise SceneError(f"{shown}: {path.suffix} is not an output format ({', '.join(NAMES)})")
    if fmt and named != fmt:
        raise SceneError(f"{shown}: the suffix {path.suffix} contradicts --format {fmt}")
    return Target(path, named)


def output_targets(
    text: str | None, names: list[str], fmt: str | None, default_folder: Path = Path(".")
) -> list[Target]:
    """The target of each of ``names`` (scene stems, or a command's one default name) for ``-o``
    as typed (``text``; None: ``default_folder``). A trailing slash, which a Path would drop, asks
    for a folder."""
    out = default_folder if text is None else Path(text)
    folder = text is None or out.is_dir() or text.endswith(("/", "\\")) or len(names) > 1
    if not folder:
        return [file_target(out, fmt)]
    if out.exists() and not out.is_dir():
        why = "several scenes need" if len(names) > 1 else "a trailing slash asks for"
        raise SceneError(f"-o {out}: {why} a folder, and this is a file")
    if len(names) > 1 and not out.exists() and format_of_suffix(out.suffix):
        # Made as a folder, this would hide every image inside something named like one image.
        raise SceneError(
            f"-o {out}: {len(names)} scenes need a folder, not an image file name "
            f"(e.g. -o {out.with_suffix('')}/)"
        )
    return [Target(out / name, fmt, append=True) for name in names]
