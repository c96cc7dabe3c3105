"""A comparison sheet written in any image format: drawn, with its labels (8-bit), or its raw linear
cells (a format that keeps floats: EXR)."""

from __future__ import annotations

from pathlib import Path


def write_sheet(sheet, target: Path, fmt: str) -> None:
    """The sheet drawn (8-bit formats: its labels and panels) or as its raw linear cells (where the
    format keeps floats), by the format's writer."""
    from lighthouse import __version__
    from lighthouse.errors import RenderError, written_error
    from lighthouse.output.formats import FORMATS
    from lighthouse.output.sheet import draw_image, float_grid, layout

    f, lay = FORMATS[fmt], layout(sheet)
    try:
        f.write(
            float_grid(sheet, lay) if f.floats else draw_image(sheet, lay),
            target,
            {"Software": f"lighthouse {__version__}"},
        )
    except OSError as exc:  # a read-only folder, a file where a folder must be, ...
        raise RenderError(f"cannot write the sheet {target}: {written_error(exc)}") from None
