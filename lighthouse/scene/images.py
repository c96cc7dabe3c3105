"""Images a scene references (albedo maps, ramp strips), read once per run with Pillow."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from lighthouse.errors import SceneError
from lighthouse.scene.meshes import shown


def read_image(path: Path) -> np.ndarray:
    """(H, W, 4) uint8 RGBA, row 0 at the top; SceneError (without location) when unreadable."""
    from PIL import Image, UnidentifiedImageError

    if not path.is_file():
        raise SceneError(f"image not found: {shown(path)}")
    try:
        with Image.open(path) as im:
            return np.asarray(im.convert("RGBA"))
    except (OSError, UnidentifiedImageError, ValueError) as exc:
        raise SceneError(f"cannot read image {shown(path)}: {exc}") from None


class ImageCache:
    """Each image file read once per run, and again when its modification time changes."""

    def __init__(self) -> None:
        self._images: dict[tuple[str, int | None], np.ndarray] = {}

    def get(self, name: str, base: Path) -> np.ndarray:
        path = (base / name).resolve()
        try:
            stamp = path.stat().st_mtime_ns
        except OSError:
            stamp = None
        key = (str(path), stamp)
        if key not in self._images:
            image = read_image(path)
            image.setflags(write=False)
            for old in [k for k in self._images if k[0] == key[0]]:  # one version per file
                del self._images[old]
            self._images[key] = image
        return self._images[key]
