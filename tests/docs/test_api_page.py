"""The API reference page (docs/api.md) documents exactly the public API: the names of
lighthouse's lazy table (lighthouse/__init__.py), each under the module that defines it."""

from __future__ import annotations

import re
from pathlib import Path

import yaml

import lighthouse

PAGE = Path(__file__).parents[2] / "docs" / "api.md"


def documented() -> dict[str, list[str]]:
    """Each ``::: lighthouse.MODULE`` block's module and its ``members`` option."""
    blocks = re.findall(r"^::: lighthouse\.(\w+)\n((?:    .*\n)*)", PAGE.read_text(), flags=re.M)
    return {module: yaml.safe_load(options)["options"]["members"] for module, options in blocks}


def test_the_api_page_documents_every_public_name_in_its_home_module():
    page = documented()
    assert sorted(page) == sorted(lighthouse._MODULES)
    for module, names in lighthouse._MODULES.items():
        assert sorted(page[module]) == sorted(names), module
    assert sorted(n for names in page.values() for n in names) == sorted(
        set(lighthouse.__all__) - {"__version__"}
    )
