"""A custom model's GLSL file (``shading.model: custom``, ``shading.glsl``): found relative to the
scene and read once at resolve, so that a missing file is an error at its key (not a failed
compile), the file is one that watch watches, and its digest tells two files' programs apart."""

from __future__ import annotations

import hashlib
from dataclasses import dataclass
from pathlib import Path

from lighthouse import limits
from lighthouse.errors import SceneError
from lighthouse.scene.source import KeyPath


def read_glsl(path: Path, written: str) -> bytes:
    """A GLSL file's bytes: a regular file of at most limits.MAX_GLSL_BYTES, checked before it is
    opened (a FIFO would block a render, or a watch, forever; /dev/zero never ends)."""
    if not path.exists():
        raise SceneError(f"GLSL file not found: {limits.cut(written)}")
    limits.check_regular_file(path, "GLSL file", limits.MAX_GLSL_BYTES)
    try:
        return path.read_bytes()
    except OSError as exc:
        raise SceneError(f"'{limits.cut(written)}' cannot be read: {exc.strerror or exc}") from None


@dataclass(frozen=True)
class ModelFile:
    """The file, resolved, and a digest of its path and content: it is in the program's defines
    (CUSTOM_MODEL_FILE), so the cache key of two different files, or of one edited, differs."""

    path: Path
    digest: str

    @property
    def define(self) -> str:
        return "h" + self.digest[:16]


def model_file(file, i: int, res) -> ModelFile | None:
    """Object ``i``'s custom model file, or None where its model is not custom; a located error at
    the shading.glsl key (the object's, else the scene's) where the file cannot be read."""
    shading = file.scene.objects[i].shading
    if shading.model != "custom" or shading.glsl is None:  # validation refused custom without a file
        return None
    src = file.source
    own: KeyPath = ("objects", i, "shading", "glsl")
    where = own if own in src.values else ("shading", "glsl")
    try:  # inside the roots (or the GLSL roots) before anything looks at it: its lines are printed
        path = res.access(file).path(shading.glsl, "GLSL file", glsl=True)
    except SceneError as exc:
        raise src.error(where, str(exc)) from None
    res.read.add(path)  # what resolving read: watch watches it, and a missing one until it appears
    try:
        data = read_glsl(path, shading.glsl)
    except SceneError as exc:
        raise src.error(where, str(exc)) from None
    digest = hashlib.sha256(str(path).encode() + b"\0" + data).hexdigest()
    return ModelFile(path, digest)


def shaders_folder(file, res) -> Path | None:
    """A scene's ``shaders:`` folder (resolved, relative to the scene, inside the folders it may
    read), or None where it names none; a located error at the key where it is outside them, not an
    existing folder, or a file system's root (every file would be inside the include sandbox)."""
    name = file.scene.shaders
    if name is None:
        return None
    shown = limits.cut(name)
    src = file.source
    try:
        folder = res.access(file).path(name, "the shaders: folder")
    except SceneError as exc:
        raise src.error(("shaders",), str(exc)) from None
    try:
        is_dir = folder.is_dir()
    except (OSError, ValueError) as exc:  # a name too long
        raise src.error(("shaders",), f"{shown!r} cannot be used as a folder: {exc}") from None
    if not is_dir:
        what = "is not a folder" if folder.exists() else "does not exist"
        raise src.error(("shaders",), f"{shown!r} {what} (resolved to {limits.shown_path(folder)})")
    if folder == folder.parent:
        raise src.error(
            ("shaders",), f"{shown!r} is the file system's root; name the folder of the GLSL files"
        )
    return folder
