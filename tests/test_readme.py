"""The README stays true: its key table is the model's, and it names the two set-up commands."""

from __future__ import annotations

import re
from pathlib import Path

from lighthouse.scene.keys import key_table

README = (Path(__file__).parents[1] / "README.md").read_text()


def test_key_table_is_generated_from_the_model():
    table = re.search(r"<!-- keys:start -->\n(.*?)\n<!-- keys:end -->", README, re.S).group(1)
    assert table == key_table(), "run: make readme-keys"


def test_setup_commands_and_images_exist():
    assert "make demo" in README and "make test" in README
    for image in re.findall(r"\((docs/images/[^)]+\.png)\)", README):
        assert (Path(__file__).parents[1] / image).is_file(), image
