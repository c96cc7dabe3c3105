"""Images a scene references (albedo maps, ramp strips), read once per run with Pillow."""

from __future__ import annotations

import contextlib
from pathlib import Path

import numpy as np

from lighthouse import limits
from lighthouse.errors import SceneError
from lighthouse.scene.access import ReadAccess
from lighthouse.scene.meshes import shown


@contextlib.contextmanager
def open_image(path: Path, name: str):
    """Pillow's image, opened (its header read, nothing decoded) and checked against the pixel
    budget of limits.py before the caller decodes it; SceneError (without location) on failure."""
    import warnings

    from PIL import Image, UnidentifiedImageError

    try:
        with warnings.catch_warnings():
            # Pillow's own guard warns (and errors past twice its limit); ours below is the stricter.
            warnings.simplefilter("ignore", Image.DecompressionBombWarning)
            im = Image.open(path)
    except Image.DecompressionBombError:
        raise SceneError(
            f"cannot read image {name}: over the limit of {limits.MAX_IMAGE_PIXELS} pixels"
        ) from None
    except (OSError, UnidentifiedImageError, ValueError, SyntaxError) as exc:
        raise SceneError(f"cannot read image {name}: {limits.cut(str(exc), 200)}") from None
    with im:
        problem = limits.pixels_problem(*im.size)
        if problem is not None:
            raise SceneError(f"cannot read image {name}: {problem}")
        yield im


def read_image(path: Path) -> np.ndarray:
    """(H, W, 4) uint8 RGBA, row 0 at the top; SceneError (without location) when unreadable."""
    try:
        regular = path.is_file()
    except (OSError, ValueError):  # a NUL, a name too long, a symlink loop
        regular = False
    if not regular:
        raise SceneError(f"image not found: {shown(path)}")
    with open_image(path, shown(path)) as im:
        try:
            return np.asarray(im.convert("RGBA"))
        except (OSError, ValueError, SyntaxError) as exc:  # a truncated or corrupt file, found decoding
            raise SceneError(f"cannot read image {shown(path)}: {limits.cut(str(exc), 200)}") from None


class ImageCache:
    """Each image file read once per run, and again when its modification time changes."""

    def __init__(self, read: set[Path] | None = None) -> None:
        self._images: dict[tuple[str, int | None], np.ndarray] = {}
        self.read = read if read is not None else set()  # every file asked for, found or not (watch)

    def get(self, name: str, access: ReadAccess, what: str = "image") -> np.ndarray:
        """The image ``name`` names, read only under ``access`` (lighthouse/scene/access.py)."""
        path = access.path(name, what)  # before anything looks at the file
        try:
            stamp = path.stat().st_mtime_ns
        except (OSError, ValueError):
            stamp = None
        self.read.add(path)
        key = (str(path), stamp)
        if key not in self._images:
            image = read_image(path)
            image.setflags(write=False)
            for old in [k for k in self._images if k[0] == key[0]]:  # one version per file
                del self._images[old]
            self._images[key] = image
        return self._images[key]
