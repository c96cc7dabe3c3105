"""Float renders to PNG (8-bit, sRGB by default, settings in text chunks) and EXR (float32 linear)."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from lighthouse.errors import RenderError
from lighthouse.output.atomic import atomic_path
from lighthouse.output.encode import to_8bit
from lighthouse.output.formats import NAMES


def write_png(
    image: np.ndarray,
    path: Path,
    encoding: str = "srgb",
    alpha: bool = False,
    text: dict[str, str] | None = None,
    level: int = 6,
) -> None:
    save_png(to_8bit(image, encoding, alpha), path, text, level)


def save_png(pixels, path: Path, text: dict[str, str] | None = None, level: int = 6) -> None:
    """8-bit (H, W, 3 or 4) pixels (or a PIL image) to a PNG with text chunks at zlib ``level``,
    written atomically."""
    from PIL import Image, PngImagePlugin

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


def write_image(
    image: np.ndarray,
    path: Path,
    fmt: str,
    encoding: str = "srgb",
    alpha: bool = False,
    text: dict[str, str] | None = None,
    level: int = 6,
) -> None:
    if not np.isfinite(image).all():
        raise RenderError(not_finite(path))
    if fmt == "png":
        write_png(image, path, encoding, alpha, text, level)
    elif fmt == "exr":
        write_exr(image, path, text)
    else:
        raise RenderError(f"unknown format '{fmt}': not one of {', '.join(NAMES)}")
