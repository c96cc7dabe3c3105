"""A scene's render written as the scene asks: its format (unless the command line decides), its
encoding, alpha where the background is transparent, and the settings that made it."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from lighthouse.output.images import save_png, write_image
from lighthouse.output.targets import Target, file_target


def has_alpha(render) -> bool:
    return len(render.background) == 4 and render.background[3] < 1.0


def settings_text(scene) -> dict[str, str]:
    """The text chunks of a PNG: the lighthouse version and the validated scene, as JSON."""
    import msgspec

    from lighthouse import __version__

    settings = msgspec.json.encode(scene.file.scene, order="sorted").decode()
    return {"Software": f"lighthouse {__version__}", "lighthouse:scene": settings}


def png_request(scene, fmt: str) -> tuple[str, bool] | None:
    """What the frame encodes on the GPU for an 8-bit PNG of ``scene`` (Frame.draw's ``encode``),
    or None where the image is written from floats (EXR)."""
    return (scene.render.encoding, has_alpha(scene.render)) if fmt == "png" else None


def write_scene_pixels(scene, pixels: np.ndarray, path: Path, text: dict | None = None) -> None:
    """The GPU-encoded 8-bit pixels of ``scene`` as its PNG, with its settings (``text``: these
    chunks instead) and zlib level."""
    save_png(pixels, path, settings_text(scene) if text is None else text, scene.render.png_compression)


def write_scene_image(
    scene, image: np.ndarray, target: Target | Path, fmt: str | None = None
) -> tuple[Path, str]:
    """Write ``image`` of ``scene`` to ``target`` (a Path is read as ``-o FILE`` with ``fmt`` as
    --format: lighthouse.output.targets); returns the path written and the format."""
    from lighthouse import __version__

    r = scene.render
    if isinstance(target, Path):
        target = file_target(target, fmt, option=None)
    path, chosen = target.final(r.format)
    text = settings_text(scene) if chosen == "png" else {"lighthouse": __version__}
    write_image(image, path, chosen, r.encoding, has_alpha(r), text, r.png_compression)
    return path, chosen
