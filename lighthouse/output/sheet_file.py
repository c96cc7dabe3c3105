"""A comparison sheet written as PNG (drawn, with its labels) or EXR (the raw linear cells)."""

from __future__ import annotations

from pathlib import Path


def write_sheet(sheet, target: Path, fmt: str) -> None:
    from lighthouse import __version__
    from lighthouse.errors import RenderError, written_error
    from lighthouse.output.images import save_png, write_exr
    from lighthouse.output.sheet import draw_image, float_grid, layout

    lay = layout(sheet)
    try:
        if fmt == "exr":
            write_exr(float_grid(sheet, lay), target)
        else:
            save_png(draw_image(sheet, lay), target, {"Software": f"lighthouse {__version__}"})
    except OSError as exc:  # a read-only folder, a file where a folder must be, ...
        raise RenderError(f"cannot write the sheet {target}: {written_error(exc)}") from None
