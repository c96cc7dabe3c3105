"""Scene YAML through libyaml's parser (fast) and PyYAML's pure-Python one (the fallback): the same
data, the same marks, and the same error for every document, good or broken (issue #12)."""

from __future__ import annotations

from pathlib import Path

import pytest

from lighthouse.errors import SceneError
from lighthouse.scene import source

ROOT = Path(__file__).parents[2]
BROKEN = {
    "unclosed flow": "a: [1, 2\n",
    "bad indent": "a:\n  b: 1\n c: 2\n",
    "tab": "a:\n\tb: 1\n",
    "mapping in a scalar": "a: b: c\n",
    "control character": "a: \x01\n",
    "unclosed quote": 'a: "abc\n',
    "duplicate key": "a: 1\na: 2\n",
    "undefined alias": "a: *x\n",
    "python tag": "a: !!python/object 1\n",
    "custom tag": "a: !foo 1\n",
    "two documents": "a: 1\n---\nb: 2\n",
    "lone surrogate": "a: \ud800\n",
    "bad escape": 'a: "\\q"\n',
    "key not a string": "1: 2\n",
    "not finite": "a: .nan\n",
    "a set": "!!set {a}\n",
    "YAML 2.0": "%YAML 2.0\n---\na: 1\n",
    "unexpected end": "a: [\n",
    "block sequence in a flow": "a: [- 1]\n",
    "DEL": "a: \x7f\n",
    "deep": "x: " + "[" * 1000 + "]" * 1000 + "\n",
    "alias bomb": "a: &a [1, 1, 1, 1, 1, 1, 1, 1]\n"
    + "".join(f"{chr(98 + i)}: &{chr(98 + i)} [{', '.join(['*' + chr(97 + i)] * 8)}]\n" for i in range(8)),
}
GOOD = {
    "empty": "",
    "a comment": "# hi\n",
    "BOM": "\ufeffa: 1\n",
    "an anchor": "a: &x [1]\nb: *x\n",
    "explicit key": "? a\n: 1\n",
    "YAML 1.1": "%YAML 1.1\n---\na: 1\n",
    "exponent without a dot": "a: 1e-4\nb: -2E+3\n",
}
FILES = sorted(
    [
        *ROOT.glob("scenes/*.yaml"),
        *ROOT.glob("tests/scene/invalid/*.yaml"),
        *ROOT.glob("tests/hostile/corpus/*.yaml"),
    ]
)


def outcome(text: str, loader_class):
    try:
        data, src = source.parse_yaml(text, "s.yaml", loader_class=loader_class)
        return "ok", data, src.values, src.keys
    except SceneError as exc:
        return "error", str(exc)
    except UnicodeEncodeError as exc:  # libyaml alone, on a lone surrogate: the default re-parses
        return "error", str(exc)


def test_libyaml_is_there():
    """PyYAML's wheels on PyPI build libyaml in; the fallback is for a build without it."""
    assert source.LOADERS["c"] is not None


@pytest.mark.parametrize("name", [*BROKEN, *GOOD, *(str(p.relative_to(ROOT)) for p in FILES)])
def test_both_parsers_agree(name):
    text = BROKEN.get(name) or GOOD.get(name)
    if text is None:
        text = (ROOT / name).read_text(encoding="utf-8", errors="surrogateescape")
    python = outcome(text, source.LOADERS["python"])
    assert outcome(text, None) == python  # the default: libyaml, and the Python words where it refuses
    assert outcome(text, source.LOADERS["c"])[0] == python[0]  # libyaml alone refuses the same
    if name in BROKEN:
        assert python[0] == "error", python
    if name in GOOD:
        assert python[0] == "ok", python


def test_a_good_document_is_parsed_by_libyaml_alone(monkeypatch):
    def refuse(self, stream):
        raise AssertionError("the Python parser ran")

    monkeypatch.setattr(source.LOADERS["python"], "__init__", refuse)
    data, src = source.parse_yaml((ROOT / "scenes" / "world.yaml").read_text(), "world.yaml")
    assert data["render"]["samples"] == 4 and src.values[("render", "samples")] == (16, 37)
