"""A scene's render written as the scene asks: its format (unless the command line decides), its
encoding, alpha where the background is transparent, and the settings that made it."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from lighthouse.output.images import write_image
from lighthouse.output.targets import Target, file_target


def has_alpha(render) -> bool:
    return len(render.background) == 4 and render.background[3] < 1.0


def settings_text(scene) -> dict[str, str]:
    """The text chunks of a PNG: the lighthouse version and the validated scene, as JSON."""
    from lighthouse import __version__

    return {"Software": f"lighthouse {__version__}", "lighthouse:scene": scene.settings.decode()}


def metadata(scene, fmt: str) -> dict[str, str]:
    """What a file of ``scene`` in format ``fmt`` carries: the scene itself where the format holds
    settings (PNG's text chunks), else the version that wrote it."""
    from lighthouse import __version__
    from lighthouse.output.formats import FORMATS

    return settings_text(scene) if FORMATS[fmt].settings else {"lighthouse": __version__}


def png_request(scene, fmt: str) -> tuple[str, bool] | None:
    """What the frame encodes on the GPU for an 8-bit file of ``scene`` (Frame.draw's ``encode``),
    or None where the format keeps the float render."""
    from lighthouse.output.formats import FORMATS

    return None if FORMATS[fmt].floats else (scene.render.encoding, has_alpha(scene.render))


def write_scene_output(
    scene, path: Path, fmt: str, image: np.ndarray | None = None, pixels=None, extra: dict | None = None
) -> Path:
    """The one write of a scene's render: ``pixels`` (the GPU-encoded 8-bit ones, png_request) or
    the float ``image`` to ``path`` in format ``fmt``, with the format's metadata (and ``extra``)
    and the scene's render settings; returns ``path``."""
    from lighthouse.output.formats import FORMATS

    text = {**metadata(scene, fmt), **(extra or {})}
    if pixels is not None and not FORMATS[fmt].floats:
        FORMATS[fmt].write(pixels, path, text, scene.render)
    else:
        r = scene.render
        write_image(image, path, fmt, r.encoding, has_alpha(r), text, r)
    return path


def write_scene_image(
    scene, image: np.ndarray, target: Target | Path, fmt: str | None = None, pixels=None
) -> tuple[Path, str]:
    """Write ``image`` of ``scene`` (or its GPU-encoded ``pixels``, where the format is 8-bit) to
    ``target`` (a Path is read as ``-o FILE`` with ``fmt`` as --format: lighthouse.output.targets);
    returns the path written and the format."""
    if isinstance(target, Path):
        target = file_target(target, fmt, option=None)
    path, chosen = target.final(scene.render.format)
    return write_scene_output(scene, path, chosen, image, pixels), chosen
