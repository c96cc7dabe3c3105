"""The key reference documents every key the model has: an independent walk of the model's types
(msgspec.inspect, not the typing walk of keys.py) finds no key path that ``key_rows()`` lacks, and
``key_rows()`` lists no key the model lacks. The manual's table (docs/scenes.md) equals ``key_table()``
(tests/test_readme.py). A key under a struct documented elsewhere counts as documented through its
row's "(keys as `shading.*`)"."""

from __future__ import annotations

import re
from typing import Annotated, Literal

import msgspec
import msgspec.inspect as mi
import pytest

from lighthouse.cli import main
from lighthouse.scene import model
from lighthouse.scene.keys import key_rows, key_table

ALIAS = re.compile(r"\(keys as `([^`]+)`\)")


def _containers(t: mi.Type, sep: str = ".") -> list[tuple[str, mi.StructType]]:
    """(separator of their keys, struct) of each struct that a key of type ``t`` holds."""
    if isinstance(t, mi.Metadata):
        return _containers(t.type, sep)
    if isinstance(t, mi.StructType):
        return [(sep, t)]
    if isinstance(t, mi.UnionType):
        return [c for u in t.types for c in _containers(u, sep)]
    if isinstance(t, (mi.ListType, mi.SetType, mi.FrozenSetType, mi.VarTupleType)):
        return _containers(t.item_type, "[]" + sep)
    if isinstance(t, mi.DictType):
        return _containers(t.value_type, ".<name>" + sep)
    return []


def model_paths(root: type) -> tuple[set[str], set[str]]:
    """Every key path of the model under ``root``, a tagged member's keys marked with its tag; and
    the paths of the tag fields among them."""
    paths: set[str] = set()
    tags: set[str] = set()

    def walk(st: mi.StructType, prefix: str, suffix: str, ancestors: tuple[type, ...]) -> None:
        if st.tag is not None:
            tags.add(f"{prefix}{st.tag_field}{suffix}")
            suffix = f"{suffix} ({st.tag})"
        for f in st.fields:
            paths.add(f"{prefix}{f.encode_name}{suffix}")
            for sep, sub in _containers(f.type):
                if sub.cls not in ancestors:  # a recursive type: its row says where its keys are
                    walk(sub, f"{prefix}{f.encode_name}{sep}", suffix, ancestors + (sub.cls,))

    walk(mi.type_info(root), "", "", (root,))
    return paths | tags, tags


MARKS = re.compile(r"^(.*?)((?: \([^()]*\))*)$")  # a key path and its tag marks, " (point)"


def documented(path: str, rows: dict[str, tuple[str, str, str]], depth: int = 0) -> bool:
    """Whether ``path`` has a row, or lies under a key whose row names where its keys are listed."""
    if path in rows:
        return True
    base, marks = MARKS.match(path).groups()
    for key, (type_text, _, _) in rows.items():
        alias = ALIAS.search(type_text)
        key_base, key_marks = MARKS.match(key).groups()
        if alias is None or not marks.startswith(key_marks) or depth > 8:
            continue
        where_base, where_marks = MARKS.match(alias.group(1)).groups()
        for sep in (".", "[].", ".<name>."):
            if base.startswith(key_base + sep):
                moved = where_base.removesuffix("*") + base[len(key_base + sep) :]
                if documented(moved + where_marks + marks[len(key_marks) :], rows, depth + 1):
                    return True
    return False


def check_rows(
    root: type, rows: list[tuple[str, str, str, str]] | None = None
) -> list[tuple[str, str, str, str]]:
    """``key_rows(root)`` (or ``rows``), checked against the independent walk of ``root``."""
    rows = key_rows(root) if rows is None else rows
    by_key = {k: (t, d, m) for k, t, d, m in rows}
    paths, tags = model_paths(root)
    assert sorted(p for p in paths if not documented(p, by_key)) == [], "keys missing from key_rows()"
    assert sorted(set(by_key) - paths) == [], "rows for keys the model does not have"
    keys = [k for k, *_ in rows]
    repeated = {k for k in keys if keys.count(k) > 1}
    assert repeated <= tags, "only a tag field has a row per member of its union"
    return rows


def test_every_key_of_the_scene_model_has_a_row():
    rows = check_rows(model.Scene)
    keys = [k for k, *_ in rows]
    # The keys a hand-kept list once missed, each listed or reached through its row.
    by_key = {k: (t, d, m) for k, t, d, m in rows}
    for path in (
        "outline.sigma (canny)",  # per method, as lights' keys are per type
        "outline.units (hull)",
        "objects[].outline.method",
        "objects[].outline.width (wireframe)",
        "shading.ramp.stops",
        "shading.gooch.b",
        "objects[].shading.gooch.warm",
        "lights[].inner (spot)",
        "lights[].type",
    ):
        assert documented(path, by_key), path
    assert keys.index("shading.gooch.b") > keys.index("shading.gooch") > keys.index("shading")
    assert "outline.sigma" not in by_key and "outline.sigma (hull)" not in by_key
    methods = [(t, d) for k, t, d, _ in rows if k == "outline.method"]
    assert methods == [("hull", "when omitted"), ("wireframe", "required"), ("sobel", "required"),
                       ("canny", "required"), ("none", "required")]


def test_every_row_has_a_meaning_and_a_readable_markdown_cell():
    for key, type_text, default, meaning in key_rows():
        assert type_text and default and meaning, key
        for cell in (key, type_text, default, meaning):
            assert "\n" not in cell and not re.search(r"(?<!\\)\|", cell), (key, cell)  # a | splits the row


# A small model with every shape the walk meets: a struct used twice, a tagged union, a recursive
# list, a dict of structs, an Optional struct.
def _d(t, text: str):
    return Annotated[t, msgspec.Meta(description=text)]


class Leaf(msgspec.Struct, frozen=True, kw_only=True):
    x: _d(int, "an x") = 1


class Round(msgspec.Struct, tag="round", tag_field="kind", frozen=True, kw_only=True):
    leaf: _d(Leaf, "a round leaf") = Leaf()


class Square(msgspec.Struct, tag="square", tag_field="kind", frozen=True, kw_only=True):
    side: _d(float, "its side") = 1.0


class Node(msgspec.Struct, frozen=True, kw_only=True):
    children: _d(list[Node] | None, "the same again") = None
    leaf: _d(Leaf | None, "a node's leaf") = None
    shapes: _d(list[Round | Square], "shapes") = msgspec.field(default_factory=list)
    mode: _d(Literal["a", "b"], "a mode") = "a"


class Root(msgspec.Struct, frozen=True, kw_only=True):
    leaf: _d(Leaf, "the first leaf") = Leaf()
    nodes: _d(list[Node], "nodes")
    table: _d(dict[str, Leaf], "leaves by name") = msgspec.field(default_factory=dict)


def test_the_walk_lists_each_struct_once_and_points_to_it_elsewhere():
    rows = check_rows(Root)
    assert [(k, t) for k, t, _, _ in rows] == [
        ("leaf", "Leaf"),
        ("nodes", "list of Node"),
        ("table", "mapping of name to Leaf (keys as `leaf.*`)"),
        ("leaf.x", "integer"),
        ("nodes[].children", "list of Node or null (keys as `nodes[].*`)"),
        ("nodes[].leaf", "Leaf or null (keys as `leaf.*`)"),
        ("nodes[].shapes", "list of Round or Square"),
        ("nodes[].mode", "a \\| b"),
        ("nodes[].shapes[].kind", "round"),
        ("nodes[].shapes[].leaf (round)", "Leaf (keys as `leaf.*`)"),
        ("nodes[].shapes[].kind", "square"),
        ("nodes[].shapes[].side (square)", "number"),
    ]
    assert dict((k, d) for k, _, d, _ in rows)["nodes"] == "required"
    assert documented("nodes[].children[].shapes[].leaf.x (round)", {k: (t, d, m) for k, t, d, m in rows})


def test_a_key_the_walk_does_not_list_is_caught():
    """The check itself fails on a key without a row, and on a row without a key."""
    rows = key_rows()
    with pytest.raises(AssertionError, match="keys missing"):
        check_rows(model.Scene, [r for r in rows if r[0] != "outline.sigma (canny)"])
    with pytest.raises(AssertionError, match="keys missing"):  # objects[].outline.* no longer reached
        check_rows(model.Scene, [(k, t.split(" (keys as")[0], d, m) for k, t, d, m in rows])
    with pytest.raises(AssertionError, match="the model does not have"):
        check_rows(model.Scene, rows + [("objects[].material.colour", "number", "1", "a misspelling")])
    by_key = {k: (t, d, m) for k, t, d, m in rows}
    assert documented("objects[].shading.model", by_key)
    assert not documented("objects[].shading.model.x", by_key)


def test_keys_command_prints_the_table_or_the_keys_under_a_prefix(capsys):
    def run(*args: str) -> tuple[int, str, str]:
        with pytest.raises(SystemExit) as exc:
            main(["keys", *args])
        out, err = capsys.readouterr()
        return exc.value.code, out, err

    assert run() == (0, key_table() + "\n", "")
    code, out, _ = run("shading.gooch.")
    lines = out.splitlines()
    assert code == 0 and lines[:2] == key_table().splitlines()[:2]
    assert [line.split("`")[1] for line in lines[2:]] == [
        k for k, *_ in key_rows() if k.startswith("shading.gooch.")
    ]
    code, out, err = run("shadng")
    assert code == 2 and out == "" and err.startswith("error: no scene key starts with 'shadng'")
