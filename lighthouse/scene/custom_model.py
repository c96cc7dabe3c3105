"""A custom model's GLSL file (``shading.model: custom``, ``shading.glsl``): found relative to the
scene and read once at resolve, so that a missing file is an error at its key (not a failed
compile), the file is one that watch watches, and its digest tells two files' programs apart."""

from __future__ import annotations

import hashlib
from dataclasses import dataclass
from pathlib import Path

from lighthouse.scene.source import KeyPath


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
    try:
        path = (file.base / shading.glsl).resolve()
    except (OSError, ValueError, RuntimeError) as exc:
        raise src.error(where, f"'{shading.glsl}' cannot be used as a file: {exc}") from None
    res.read.add(path)  # what resolving read: watch watches it, and a missing one until it appears
    try:
        data = path.read_bytes()
    except FileNotFoundError:
        raise src.error(where, f"GLSL file not found: {shading.glsl}") from None
    except IsADirectoryError:
        raise src.error(where, f"'{shading.glsl}' is a folder, not a GLSL file") from None
    except OSError as exc:
        raise src.error(where, f"'{shading.glsl}' cannot be read: {exc.strerror or exc}") from None
    digest = hashlib.sha256(str(path).encode() + b"\0" + data).hexdigest()
    return ModelFile(path, digest)
