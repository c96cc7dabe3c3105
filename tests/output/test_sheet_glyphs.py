"""Every character a sheet draws is one its font has (issue #25: every time label showed a
missing-glyph box, "80.8□ms", the default font having no no-break space)."""

from __future__ import annotations

from pathlib import Path

import pytest

import lighthouse
from lighthouse.output import sheet as sheets

ROOT = Path(__file__).parents[2]


def _missing(char: str, size: int) -> bool:
    """Whether the font draws ``char`` as its missing-glyph box (the shape of U+FFFF, a non-character)."""
    f = sheets.font(size)
    mask, box = f.getmask(char), f.getmask("\uffff")
    return not char.isspace() and (mask.size, bytes(mask)) == (box.size, bytes(box))


@pytest.mark.parametrize("char", ["\u00a0", "\u00d7", "\u2014", "\u2264", "\u00b2", "\u2192"])
def test_each_replacement_is_needed_and_drawn(char):
    assert _missing(char, 14) or char == "\u00a0"  # the box is what a no-break space drew
    assert not any(_missing(c, 14) for c in sheets.drawable(char))


def test_the_check_finds_a_missing_glyph():
    assert _missing("\u2264", 14) and not _missing("m", 14) and not _missing(" ", 14)


def test_a_compare_sheets_every_label_is_drawn_with_glyphs_the_font_has():
    """A sheet with a title, headers, per-cell labels, times (with their no-break space), errors,
    notes of keys left out, a scale bar and footnotes."""
    sheet = lighthouse.compare(
        ROOT / "scenes" / "toon_sphere.yaml",
        {"shading.model": ["cel", "lambert"]},
        reference=True,
        diff=True,
        size=(48, 48),
    )
    texts = sheets.layout(sheet.content).texts
    drawn = "".join(text for _, text, _ in texts)
    assert "\u00a0ms" in drawn  # the times are there, kept on one line
    missing = {c for kind, text, _ in texts for c in sheets.drawable(text) if _missing(c, sheets.SIZES[kind])}
    assert not missing, missing


@pytest.mark.parametrize(
    ("worst", "scale"),
    [(0.4, 1.0), (3.0, 5.0), (17.0, 20.0), (180.0, 200.0), (201.0, 255.0), (255.0, 255.0), (300.0, 500.0)],
)
def test_the_heat_maps_scale_ends_where_8_bit_values_can(worst, scale):
    """A round end, but never past 255 steps for differences within them (it read 500 steps)."""
    from lighthouse.output.heatmap import nice_scale

    assert nice_scale(worst) == scale
