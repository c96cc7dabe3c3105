"""The image formats' table (lighthouse/output/formats.py) is what every write and read goes through:
each entry's writer and reader agree with each other and with what the entry says it keeps, the
scene model spells the same names, and no module outside the table branches on a format's name
(issue #24: adding a format touches its entry and its writer)."""

from __future__ import annotations

import re
import typing
from pathlib import Path

import numpy as np
import pytest

from lighthouse.output.encode import linear_to_srgb
from lighthouse.output.formats import FORMATS, NAMES, format_of_suffix
from lighthouse.output.images import write_image
from lighthouse.scene.model import Render

ROOT = Path(__file__).parents[2]


def ramp() -> np.ndarray:
    """A float image past 1 and below 0 (what an 8-bit format must clip), alpha 1."""
    h, w = 6, 10
    rgb = np.linspace(-0.2, 1.6, h * w * 3).reshape(h, w, 3)
    return np.concatenate([rgb, np.ones((h, w, 1))], -1).astype(np.float32)


@pytest.mark.parametrize("name", NAMES)
def test_each_format_reads_back_what_it_wrote_as_its_entry_says(tmp_path, name):
    f = FORMATS[name]
    path = tmp_path / f"a{f.suffix}"
    image = ramp()
    write_image(image, path, name, text={"note": "kept"})
    back = f.read(path)
    assert back.shape == image.shape and back.dtype == np.float32
    if f.floats:
        np.testing.assert_array_equal(back, image)  # float32 kept exactly
    else:  # 8-bit sRGB: clipped to [0, 1], then within half a code of the value
        expected = np.clip(image[..., :3], 0.0, 1.0)
        codes = np.abs(linear_to_srgb(back[..., :3]) - linear_to_srgb(expected)) * 255
        assert codes.max() <= 0.5 + 1e-3, codes.max()
    assert f.read_text(path).get("note") == "kept"  # the metadata the writer was given
    assert format_of_suffix(f.suffix.upper()) == name


def test_the_scene_model_spells_the_table_names_and_its_png_level_is_the_one_default(tmp_path):
    hint = typing.get_type_hints(Render, include_extras=True)["format"]
    assert set(typing.get_args(typing.get_args(hint)[0])) == set(NAMES)
    from lighthouse.output.images import default_png_level

    assert default_png_level() == Render().png_compression


def test_no_module_outside_the_table_branches_on_a_format_name():
    """A comparison with a format's name or suffix (== "png", in (".png", ".exr"), ...) anywhere
    in the package but the table: what the table's fields (floats, settings, web) say instead."""
    quoted = (
        "|".join(re.escape(n) for n in NAMES) + "|" + "|".join(re.escape(f.suffix) for f in FORMATS.values())
    )
    compare = re.compile(rf"""(==|!=|\bin)\s*\(?\s*["']({quoted})["']|["']({quoted})["']\s*(==|!=)""")
    found = [
        f"{path.relative_to(ROOT)}:{n}: {line.strip()}"
        for path in sorted((ROOT / "lighthouse").rglob("*.py"))
        if path.name != "formats.py"
        for n, line in enumerate(path.read_text().splitlines(), 1)
        if compare.search(line)
    ]
    assert not found, "\n".join(found)
