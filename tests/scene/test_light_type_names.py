"""Each light type is named where it is defined and nowhere it is merely used (issue #24): its
module (scene/lights/<type>.py), the table's list, its GLSL chunk, and the exact reference's formula
(exact/, which keeps its own code and reads the names alone). Everything else reads the table. A
name here is what code can dispatch on: the type as a string, its GLSL names (``<type>_light``,
``<MACRO>_...``, ``NUM_<MACRO>_LIGHTS``), its classes; prose in comments is not counted."""

from __future__ import annotations

import io
import re
import tokenize
from pathlib import Path

from lighthouse.scene.lights import TABLE

ROOT = Path(__file__).parents[2]
MOST = 5


def _code(path: Path) -> str:
    """The file without its comments (and a Python file without its docstrings' prose kept apart:
    strings stay, since a string is what code compares a type's name with)."""
    text = path.read_text(encoding="utf-8")
    if path.suffix == ".py":
        kept = [
            tok.string
            for tok in tokenize.generate_tokens(io.StringIO(text).readline)
            if tok.type not in (tokenize.COMMENT,)
            and not (tok.type == tokenize.STRING and tok.string.startswith(('"""', "'''")))
        ]
        return " ".join(kept)
    return re.sub(r"//[^\n]*", "", text)


def _pattern(name: str, macro: str) -> re.Pattern:
    cls = name.capitalize()
    return re.compile(
        rf"[\"']{name}[\"']|\b{name}_light\b|\b{macro}_[A-Z]|\bNUM_{macro}_LIGHTS\b|\b{cls}(World|Scene)?Light\b"
    )


def naming_files() -> dict[str, list[str]]:
    files = [
        p
        for folder in ("lighthouse", "glsl")
        for p in sorted((ROOT / folder).rglob("*"))
        if p.suffix in (".py", ".glsl", ".frag", ".vert") and "__pycache__" not in p.parts
    ]
    code = {p: _code(p) for p in files}
    return {
        name: [p.relative_to(ROOT).as_posix() for p in files if _pattern(name, t.macro).search(code[p])]
        for name, t in TABLE.items()
    }


def test_each_built_in_type_is_named_in_at_most_five_files():
    named = naming_files()
    for name, where in named.items():
        assert len(where) <= MOST, f"{name} is named in {len(where)} files: {where}"
        assert f"lighthouse/scene/lights/{name}.py" in where and f"glsl/lights/{name}.glsl" in where


def test_the_pattern_finds_a_name_where_code_dispatches_on_it(tmp_path):
    """The check could fail: a module comparing a type's name is found, a comment naming it is not."""
    p = _pattern("spot", "SPOT")
    assert p.search(_code_of(tmp_path, "x.py", 'if light.type == "spot":\n    pass\n'))
    assert p.search(_code_of(tmp_path, "x.glsl", "int k = SPOT_BASE + i;\n"))
    assert not p.search(_code_of(tmp_path, "y.py", '# a "spot" light here\nx = 1\n'))
    assert not p.search(_code_of(tmp_path, "y.glsl", "// spot_light(i) reads it\n"))


def _code_of(tmp_path: Path, name: str, text: str) -> str:
    path = tmp_path / name
    path.write_text(text)
    return _code(path)
