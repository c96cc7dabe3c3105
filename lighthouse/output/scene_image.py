"""A scene's render written as the scene asks: its format (unless the command line decides), its
encoding, alpha where the background is transparent, and the settings that made it."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from lighthouse.output.images import write_image


def has_alpha(render) -> bool:
    return len(render.background) == 4 and render.background[3] < 1.0


def settings_text(scene) -> dict[str, str]:
    """The text chunks of a PNG: the lighthouse version and the validated scene, as JSON."""
    import msgspec

    from lighthouse import __version__

    settings = msgspec.json.encode(scene.file.scene, order="sorted").decode()
    return {"Software": f"lighthouse {__version__}", "lighthouse:scene": settings}


def write_scene_image(scene, image: np.ndarray, target: Path, fmt: str | None = None) -> tuple[Path, str]:
    """Write ``image`` of ``scene`` to ``target`` (its suffix added if it has none of the format's);
    returns the path written and the format."""
    from lighthouse import __version__

    r = scene.render
    chosen = fmt or r.format
    path = target if target.suffix.lower() == f".{chosen}" else target.with_name(f"{target.name}.{chosen}")
    text = settings_text(scene) if chosen == "png" else {"lighthouse": __version__}
    write_image(image, path, chosen, r.encoding, has_alpha(r), text)
    return path, chosen
