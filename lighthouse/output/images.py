"""The image formats' writers and readers (lighthouse/output/formats.py names them): PNG (8-bit,
sRGB by default, settings in text chunks) and EXR (float32 linear); write_image writes a float
render in any of them."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from lighthouse.errors import RenderError, SceneError
from lighthouse.output.atomic import atomic_path
from lighthouse.output.encode import to_8bit
from lighthouse.output.formats import FORMATS, NAMES


def default_png_level() -> int:
    """The PNG zlib level where no scene sets one: the scene model's default (one default)."""
    import msgspec

    from lighthouse.scene.model import Render

    return next(f.default for f in msgspec.structs.fields(Render) if f.name == "png_compression")


def write_png(
    image: np.ndarray,
    path: Path,
    encoding: str = "srgb",
    alpha: bool = False,
    text: dict[str, str] | None = None,
    level: int | None = None,
) -> None:
    save_png(to_8bit(image, encoding, alpha), path, text, level)


def save_png(pixels, path: Path, text: dict[str, str] | None = None, level: int | None = None) -> None:
    """8-bit (H, W, 3 or 4) pixels (or a PIL image) to a PNG with text chunks at zlib ``level``
    (None: the scene model's default), written atomically."""
    from PIL import Image, PngImagePlugin

    if level is None:
        level = default_png_level()
    info = PngImagePlugin.PngInfo()
    for key, value in (text or {}).items():
        info.add_itxt(key, value)
    with atomic_path(path) as tmp:
        image = (
            pixels
            if isinstance(pixels, Image.Image)
            else Image.fromarray(pixels, "RGBA" if pixels.shape[-1] == 4 else "RGB")
        )
        image.save(tmp, format="PNG", pnginfo=info, compress_level=level)


def not_finite(path: Path) -> str:
    return f"{path}: the render holds NaN or Inf values; nothing was written"


def write_exr(image: np.ndarray, path: Path, text: dict[str, str] | None = None) -> None:
    import OpenEXR  # about 0.2 s to import: only EXR output pays for it

    header = {"compression": OpenEXR.ZIP_COMPRESSION, "type": OpenEXR.scanlineimage}
    header.update({k: v for k, v in (text or {}).items()})
    rgba = np.ascontiguousarray(image, dtype=np.float32)
    channels = {"RGBA": rgba}
    with atomic_path(path) as tmp, OpenEXR.File(header, channels) as f:
        f.write(str(tmp))


def read_exr(path: Path) -> np.ndarray:
    import OpenEXR

    with OpenEXR.File(str(path)) as f:
        channels = f.channels()
        if "RGBA" in channels:
            return np.asarray(channels["RGBA"].pixels, dtype=np.float32)
        return np.stack(
            [np.asarray(channels[c].pixels, dtype=np.float32) for c in "RGBA" if c in channels], -1
        )


def png_writer(pixels, path: Path, text: dict[str, str], render=None) -> None:
    save_png(pixels, path, text, None if render is None else render.png_compression)


def exr_writer(image: np.ndarray, path: Path, text: dict[str, str], render=None) -> None:
    write_exr(image, path, text)


def png_text(path: Path) -> dict:
    from PIL import Image

    with Image.open(path) as im:
        return dict(im.info)


def exr_text(path: Path) -> dict:
    import OpenEXR

    with OpenEXR.File(str(path), header_only=True) as f:
        return dict(f.header())


def read_8bit(path: Path) -> np.ndarray:
    """An 8-bit image (any Pillow reads) as linear float RGBA: sRGB decoded, alpha kept."""
    from lighthouse.output.encode import srgb_to_linear
    from lighthouse.scene.images import read_image

    rgba = read_image(path).astype(np.float64) / 255.0
    return np.concatenate([srgb_to_linear(rgba[..., :3]), rgba[..., 3:]], -1).astype(np.float32)


def read_exr_checked(path: Path) -> np.ndarray:
    """An EXR file as float RGBA, its size checked against the pixel budget before decoding; every
    failure a SceneError (OpenEXR raises plain Exceptions for unreadable files)."""
    import OpenEXR

    from lighthouse import limits

    try:
        limits.check_regular_file(path, "image", limits.MAX_MESH_FILE_BYTES)
        with OpenEXR.File(str(path), header_only=True) as f:
            lo, hi = f.header()["dataWindow"]
        problem = limits.pixels_problem(int(hi[0] - lo[0] + 1), int(hi[1] - lo[1] + 1))
        if problem is not None:
            raise SceneError(f"cannot read image {path}: {problem}")
        image = read_exr(path)
    except SceneError:
        raise
    except Exception as exc:
        raise SceneError(f"cannot read image {path}: {exc}") from None
    if image.shape[-1] == 3:
        image = np.concatenate([image, np.ones_like(image[..., :1])], -1)
    return image.astype(np.float32)


def write_image(
    image: np.ndarray,
    path: Path,
    fmt: str,
    encoding: str = "srgb",
    alpha: bool = False,
    text: dict[str, str] | None = None,
    render=None,
) -> None:
    """A float render to ``path`` in format ``fmt``: as it is where the format keeps floats, else
    encoded to 8 bits (``encoding``, with alpha or not); ``render``: the scene's render settings."""
    if not np.isfinite(image).all():
        raise RenderError(not_finite(path))
    f = FORMATS.get(fmt)
    if f is None:
        raise RenderError(f"unknown format '{fmt}': not one of {', '.join(NAMES)}")
    f.write(image if f.floats else to_8bit(image, encoding, alpha), path, text or {}, render)
