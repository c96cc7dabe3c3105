"""Comparison sheets: renders laid side by side in labelled grids, drawn with Pillow.

The layout is computed first (``layout``), as rectangles, so that tests can check the geometry
and find the labels; ``draw`` paints it as 8-bit RGB and ``float_grid`` places the raw linear
cells at the same rectangles for EXR. Text sits only on the sheet's own background, never over
a render, so its contrast holds whatever the renders look like.
"""

from __future__ import annotations

import textwrap
from dataclasses import dataclass, field

import numpy as np

from lighthouse.output.encode import to_8bit
from lighthouse.output.heatmap import colormap, heatmap

PAD, GAP = 16, 8
BG, FG, MUTED, ERROR_BG = (250, 250, 248), (20, 20, 24), (90, 90, 100), (120, 20, 24)
ROW_HEADER_MAX = 180  # pixels: longer row headers wrap
FOOTNOTE_MIN = 420  # pixels: footnotes wrap at the grids' width, or this on a narrow sheet
SIZES = {"title": 22, "heading": 17, "header": 15, "label": 13, "note": 12, "footer": 12}


@dataclass
class Cell:
    image: np.ndarray | None  # (H, W, 4) linear float; None: an error tile
    label: str  # the cell's settings
    notes: tuple[str, ...] = ()  # lines under the label (error against the reference, time)
    error: str | None = None
    diff: np.ndarray | None = None  # (H, W) difference in 8-bit steps, drawn as a heat map


@dataclass
class Grid:
    heading: str | None
    row_headers: list[str]
    col_headers: list[str]
    cells: list[list[Cell]]


@dataclass
class Sheet:
    title: str
    grids: list[Grid]
    footer: str
    diff_scale: float | None = None  # the heat maps' full scale, in 8-bit steps
    encoding: str = "srgb"
    footnotes: tuple[str, ...] = ()  # above the footer: what cells left out, their warnings


@dataclass
class Layout:
    size: tuple[int, int]
    cell_size: tuple[int, int]
    texts: list[tuple[str, str, tuple[int, int]]] = field(default_factory=list)  # (kind, text, xy)
    images: dict[tuple[int, int, int], tuple[int, int]] = field(default_factory=dict)  # (g, r, c) -> xy
    diffs: dict[tuple[int, int, int], tuple[int, int]] = field(default_factory=dict)
    scale_bar: tuple[int, int, int, int] | None = None  # x, y, w, h


_FONTS: dict[int, object] = {}


def font(size: int):
    from PIL import ImageFont

    if size not in _FONTS:
        _FONTS[size] = ImageFont.load_default(size=size)
    return _FONTS[size]


# Characters labels may hold that Pillow's default font draws as a missing-glyph box, drawn as
# ones it has: the no-break space keeping "80.8 ms" on one line (jobs/comparison.py time_note) as
# a space; a scene's own text (a name, a warning) may hold the others.
_AS_DRAWN = str.maketrans(
    {
        "\u00a0": " ",
        "\u00d7": "x",  # multiplication sign
        "\u2014": "-",  # em dash
        "\u2013": "-",  # en dash
        "\u2264": "<=",
        "\u2265": ">=",
        "\u00b2": "^2",
        "\u2192": "->",
        "\u00b5": "u",  # micro sign
    }
)


def drawable(text: str) -> str:
    """``text`` as the sheet draws it: each character one its font has (tests/output/test_sheet_glyphs.py)."""
    return text.translate(_AS_DRAWN)


def text_size(text: str, kind: str) -> tuple[int, int]:
    if not text:
        return 0, 0
    return int(font(SIZES[kind]).getbbox(drawable(text))[2]), int(SIZES[kind] * 1.35)


def wrap(text: str, kind: str, width: int) -> list[str]:
    """Lines of ``text`` no wider than ``width`` pixels, broken at spaces, commas and '=' first."""
    words = text.replace(", ", ",\0").replace("=", "=\0").split("\0")
    words = [w for part in words for w in part.split(" ")]
    lines, line = [], ""
    for w in words:
        sep = "" if not line or line.endswith(("=", ",")) else " "
        candidate = line + sep + w
        if line and text_size(candidate, kind)[0] > width:
            lines.append(line)
            line = w
        else:
            line = candidate
    return [*lines, line] if line else lines


def wrap_words(text: str, kind: str, width: int) -> list[str]:
    """Prose wrapped at spaces only, every character kept (joined by spaces it is the text again)."""
    lines: list[str] = []
    for word in text.split(" "):
        if lines and text_size(f"{lines[-1]} {word}", kind)[0] <= width:
            lines[-1] += f" {word}"
        else:
            lines.append(word)
    return lines


def _cell_size(sheet: Sheet) -> tuple[int, int]:
    shapes = [c.image.shape[:2] for g in sheet.grids for row in g.cells for c in row if c.image is not None]
    if not shapes:
        return 256, 256
    return max(s[1] for s in shapes), max(s[0] for s in shapes)


def _cell_lines(cell: Cell, width: int) -> list[tuple[str, str]]:
    """(kind, line) under a cell, wrapped to its width: one setting a line, then the notes."""
    lines = [("label", ln) for part in cell.label.split("\n") for ln in wrap(part, "label", width)]
    lines += [("note", ln) for note in cell.notes for ln in wrap(note, "note", width)]
    return lines


def layout(sheet: Sheet) -> Layout:
    cw, ch = _cell_size(sheet)
    diff_h = ch + GAP if any(c.diff is not None for g in sheet.grids for row in g.cells for c in row) else 0
    out = Layout((0, 0), (cw, ch))
    y = PAD
    out.texts.append(("title", sheet.title, (PAD, y)))
    y += text_size(sheet.title, "title")[1] + GAP
    width = 0
    for gi, grid in enumerate(sheet.grids):
        if grid.heading:
            out.texts.append(("heading", grid.heading, (PAD, y)))
            y += text_size(grid.heading, "heading")[1] + GAP
        row_lines = [wrap(h, "header", ROW_HEADER_MAX) for h in grid.row_headers]
        header_w = max([text_size(ln, "header")[0] for lines in row_lines for ln in lines] + [0])
        x0 = PAD + (header_w + GAP if header_w else 0)
        if any(grid.col_headers):
            col_lines = [wrap(h, "header", cw) for h in grid.col_headers]
            line_h = text_size("Ag", "header")[1]
            for c, lines in enumerate(col_lines):
                for k, ln in enumerate(lines):
                    out.texts.append(("header", ln, (x0 + c * (cw + GAP), y + k * line_h)))
            y += line_h * max(len(lines) for lines in col_lines)
        for r, row in enumerate(grid.cells):
            if r < len(row_lines):
                line_h = text_size("Ag", "header")[1]
                top = y + ch // 2 - line_h * len(row_lines[r]) // 2
                for k, ln in enumerate(row_lines[r]):
                    out.texts.append(("header", ln, (PAD, top + k * line_h)))
            below = max(len(_cell_lines(c, cw)) for c in row)
            for c, cell in enumerate(row):
                x = x0 + c * (cw + GAP)
                out.images[(gi, r, c)] = (x, y)
                if cell.diff is not None:
                    out.diffs[(gi, r, c)] = (x, y + ch + GAP)
                ty = y + ch + diff_h + 4
                for kind, line in _cell_lines(cell, cw):
                    out.texts.append((kind, line, (x, ty)))
                    ty += text_size(line, kind)[1]
            width = max(width, x0 + len(row) * (cw + GAP) - GAP + PAD)
            y += ch + diff_h + 4 + below * text_size("Ag", "label")[1] + GAP
        y += GAP
    if sheet.diff_scale is not None:
        out.scale_bar = (PAD, y, min(320, max(width - 2 * PAD, 120)), 14)
        out.texts.append(("note", "0", (PAD, y + 16)))
        label = f"{sheet.diff_scale:g} steps (|difference|, 8-bit)"
        out.texts.append(("note", label, (PAD + out.scale_bar[2] - text_size(label, "note")[0], y + 16)))
        y += 16 + text_size("Ag", "note")[1] + GAP
    for note in sheet.footnotes:  # wrapped to the grids' width (a located warning is long)
        for line in wrap_words(note, "footer", max(width - 2 * PAD, FOOTNOTE_MIN)):
            out.texts.append(("footer", line, (PAD, y)))
            y += text_size(line, "footer")[1]
    out.texts.append(("footer", sheet.footer, (PAD, y)))
    y += text_size(sheet.footer, "footer")[1] + PAD
    width = max(width, PAD * 2 + max(text_size(t, k)[0] for k, t, _ in out.texts))
    out.size = (width, y)
    return out


def _error_tile(message: str, size: tuple[int, int]) -> np.ndarray:
    from PIL import Image, ImageDraw

    tile = Image.new("RGB", size, ERROR_BG)
    d = ImageDraw.Draw(tile)
    y = 8
    for line in textwrap.wrap("render failed: " + message, max(10, int(size[0] / 7)))[:12]:
        d.text((8, y), line, fill=(255, 235, 235), font=font(SIZES["note"]))
        y += 16
    return np.asarray(tile)


def draw(sheet: Sheet, lay: Layout | None = None) -> np.ndarray:
    """The sheet as (H, W, 3) uint8, each cell encoded like PNG output (sRGB by default)."""
    return np.asarray(draw_image(sheet, lay))


def draw_image(sheet: Sheet, lay: Layout | None = None):
    """The sheet as a PIL image (written as it is: a 256-cell sheet is 60 MB, not copied twice)."""
    from PIL import Image, ImageDraw

    lay = lay or layout(sheet)
    canvas = Image.new("RGB", lay.size, BG)
    for (g, r, c), (x, y) in lay.images.items():
        cell = sheet.grids[g].cells[r][c]
        if cell.image is None and cell.error is None:
            pass  # no image and no failure (no exact reference of a custom model): its notes say why
        elif cell.image is None:
            canvas.paste(Image.fromarray(_error_tile(cell.error, lay.cell_size)), (x, y))
        else:
            canvas.paste(Image.fromarray(tile_8bit(cell.image, sheet.encoding)), (x, y))
        if cell.diff is not None:
            canvas.paste(Image.fromarray(heatmap(cell.diff, sheet.diff_scale or 1.0)), lay.diffs[(g, r, c)])
    if lay.scale_bar is not None:
        x, y, w, h = lay.scale_bar
        bar = np.repeat(colormap(np.linspace(0, 1, w))[None], h, axis=0)
        canvas.paste(Image.fromarray(bar), (x, y))
    d = ImageDraw.Draw(canvas)
    colours = {"title": FG, "heading": FG, "header": FG, "label": FG, "note": MUTED, "footer": MUTED}
    for kind, text, xy in lay.texts:
        d.text(xy, drawable(text), fill=colours[kind], font=font(SIZES[kind]))
    return canvas


def tile_8bit(image: np.ndarray, encoding: str = "srgb") -> np.ndarray:
    """A cell as the sheet shows it: (H, W, 3) uint8, transparency over the sheet's background,
    encoded like PNG output; an already reduced cell (lighthouse/jobs/sweep.py) as it is."""
    if image.dtype == np.uint8:
        return image
    return to_8bit(_flatten(image), encoding)


def _flatten(image: np.ndarray) -> np.ndarray:
    """A render with transparency shown over the sheet's background."""
    if image.shape[-1] == 4 and (image[..., 3] < 1).any():
        bg = (np.asarray(BG, np.float64) / 255.0) ** 2.2
        a = np.clip(image[..., 3:4], 0, 1)
        return np.concatenate([image[..., :3] * a + bg * (1 - a), np.ones_like(a)], axis=-1)
    return image


def float_grid(sheet: Sheet, lay: Layout | None = None) -> np.ndarray:
    """The cells' linear values at their places on the sheet (no text), (H, W, 4) float32, for EXR."""
    lay = lay or layout(sheet)
    out = np.zeros((lay.size[1], lay.size[0], 4), np.float32)
    for (g, r, c), (x, y) in lay.images.items():
        cell = sheet.grids[g].cells[r][c]
        if cell.image is not None:
            if cell.image.dtype == np.uint8:
                raise ValueError("an EXR sheet needs the cells' float images (sweep(floats=True))")
            h, w = cell.image.shape[:2]
            out[y : y + h, x : x + w] = cell.image
    return out
