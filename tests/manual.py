"""The manual's text for the tests that keep it true: the README (the front door) and every page
of the documentation site (docs/*.md), and a page's section by its heading."""

from __future__ import annotations

import re
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
README = ROOT / "README.md"
PAGES = sorted((ROOT / "docs").glob("*.md"))


def page(name: str) -> str:
    """A page of the manual by its file name (``scenes.md``), or the README (``README.md``)."""
    return (README if name == "README.md" else ROOT / "docs" / name).read_text(encoding="utf-8")


def manual() -> str:
    """Every page and the README, one after another."""
    return "\n".join(p.read_text(encoding="utf-8") for p in (README, *PAGES))


def section(title: str) -> str:
    """The text under the heading ``title`` (``#`` or ``##``), in whichever page holds it, up to
    the next ``#`` or ``##`` heading (a page's title and its ``##`` sections are siblings here, as
    they were sections of one README)."""
    for p in (README, *PAGES):
        text = p.read_text(encoding="utf-8")
        m = re.search(rf"^(#{{1,2}}) {re.escape(title)}\n", text, re.M)
        if m:
            rest = text[m.end() :]
            stop = re.search(r"^#{1,2} ", rest, re.M)
            return rest[: stop.start()] if stop else rest
    raise AssertionError(f"no page of the manual has the heading {title!r}")
