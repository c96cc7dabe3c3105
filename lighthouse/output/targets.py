"""Where an image is written and in which format: the one rule that render, watch and compare
apply to ``-o`` and ``--format``.

- The format is --format, else the file suffix where it names one (``out.exr``), else the scene's
  ``render.format`` (compare: png). A suffix that names no format (``out.jpg``) is an error, and so
  is one that contradicts --format; a name without a suffix gets the format's.
- A folder (one that exists, a trailing slash, or several images to write) gets
  ``<name>.<format>`` for each name, the suffix always added: ``x.png.yaml`` gives ``x.png.png``.
- The target must be a regular file or not exist: the image is written to a temporary file beside
  it and renamed over it, which a device (``/dev/null``), a pipe or a folder cannot take.
- A sequence (``--frames``, ``--turntable``) goes to one video where ``-o`` has a video suffix
  (lighthouse/output/video.py's table), else to a folder of frames: a trailing slash, an existing
  folder or a name without a suffix. Any other suffix is an error, and so is a video name that is
  a folder or a place where no file can be made: all checked before the first frame renders,
  since a video's target is otherwise met only after its last frame.
"""

from __future__ import annotations

import os
import secrets
import stat
from dataclasses import dataclass, replace
from pathlib import Path

from lighthouse.errors import SceneError
from lighthouse.output import video
from lighthouse.output.formats import FORMATS, NAMES, format_of_suffix
from lighthouse.signals import held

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


@dataclass(frozen=True)
class SequenceTarget:
    """Where a sequence goes: one video file, or (``video`` None) the folder ``folder`` of frames,
    as ``-o`` would be typed with its trailing slash."""

    video: Path | None = None
    folder: str = "./"


def sequence_target(text: str | None) -> SequenceTarget:
    """``-o`` of ``--frames`` or ``--turntable`` (None: the current folder), its place checked."""
    if text is None:
        check_writable(Path("."), "the current folder")
        return SequenceTarget()
    path, shown = Path(text), f"-o {text}"
    slash = text.endswith(("/", "\\"))  # a folder, whatever its name looks like
    if not slash and video.video_kind(path) is not None:
        if path.is_dir():
            raise SceneError(f"{shown}: a folder, not a video file (-o {text}/ writes the frames into it)")
        check_replaceable(path, shown)
        check_writable(path.parent, shown)
        return SequenceTarget(video=path)
    if not (slash or path.is_dir()):
        if path.suffix and format_of_suffix(path.suffix):
            raise SceneError(
                f"{shown}: a sequence of images is written to a folder (-o {path.with_suffix('')}/) "
                f"or a video ({', '.join(video.SUFFIXES)})"
            )
        if path.suffix:
            raise SceneError(
                f"{shown}: {path.suffix} is not a video format ({', '.join(video.NAMES)}); "
                f"a folder of frames is -o {text}/"
            )
        if path.exists():
            raise SceneError(f"{shown}: a file, not a folder: a sequence of images is written to a folder")
    check_writable(path, shown)
    return SequenceTarget(folder=text if slash else text + "/")


def check_writable(folder: Path, shown: str) -> None:
    """An error unless a file can be made in ``folder``: the nearest part of it that exists (the
    rest is made on writing) must be a folder that takes a new file. Tried for real with an empty
    file made and removed at once: permissions (root ignores them), read-only mounts and /proc all
    answer the same way then."""
    for place in (folder, *folder.parents):
        try:
            mode = place.stat().st_mode
        except (FileNotFoundError, NotADirectoryError):
            continue
        if not stat.S_ISDIR(mode):
            raise SceneError(f"{shown}: {place} is not a folder")
        probe = place / f".lighthouse-probe-{secrets.token_hex(4)}"
        try:
            with held():  # a signal between the two calls would leave the probe
                os.close(os.open(probe, os.O_WRONLY | os.O_CREAT | os.O_EXCL, 0o600))
                os.unlink(probe)
        except OSError as exc:
            raise SceneError(f"{shown}: cannot write in {place} ({exc.strerror or exc})") from None
        return
