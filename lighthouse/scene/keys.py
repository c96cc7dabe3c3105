"""The scene-key reference (key, type, default, meaning), generated from the model's own descriptions.

The rows come from a walk of the model's types from ``Scene`` (struct fields, Optional, lists, dicts,
tagged unions), so a key added to the model is listed without touching this file.
"""

from __future__ import annotations

import types
import typing
from collections import deque

import msgspec

from lighthouse.scene import model


def _describe(t) -> tuple[str, str]:
    """(type text, description) of an annotation, unwrapping Annotated and Optional."""
    desc = ""
    if typing.get_origin(t) is typing.Annotated:
        for meta in t.__metadata__:
            if isinstance(meta, msgspec.Meta) and meta.description and meta.description != "number":
                desc = desc or meta.description
        return _describe(t.__origin__)[0], desc
    origin, args = typing.get_origin(t), typing.get_args(t)
    if origin is typing.Literal:
        return " \\| ".join(args), desc
    if origin in (typing.Union, types.UnionType):
        return " or ".join(_describe(a)[0] for a in args), desc
    if origin is tuple:
        return f"[{', '.join(_describe(a)[0] for a in args)}]", desc
    if origin is list:
        return f"list of {_describe(args[0])[0]}", desc
    if origin is dict:
        return f"mapping of name to {_describe(args[1])[0]}", desc
    if t is type(None):
        return "null", desc
    names = {"float": "number", "int": "integer", "str": "string", "bool": "true \\| false", "Any": "value"}
    name = getattr(t, "__name__", str(t))
    return names.get(name, name), desc


def _default(f: msgspec.structs.FieldInfo, desc: str) -> str:
    if f.default is not msgspec.NODEFAULT:
        value = f.default
    elif f.default_factory is not msgspec.NODEFAULT:
        value = f.default_factory()
    else:
        return "required"
    if isinstance(value, msgspec.Struct):
        return "see below"
    if value is None:
        return "auto" if "default:" in desc else "none"
    if isinstance(value, (tuple, list)):
        return "[" + ", ".join(f"{v:g}" if isinstance(v, float) else str(v) for v in value) + "]"
    if isinstance(value, bool):
        return str(value).lower()
    return f"{value:g}" if isinstance(value, float) else str(value)


def _is_struct(t) -> bool:
    return isinstance(t, type) and issubclass(t, msgspec.Struct)


def _nested(t, sep: str = ".") -> tuple[str, tuple[type, ...]]:
    """The structs a key's type holds, and how their keys follow the key ("." or "[]." for a list).

    Several structs are a tagged union (msgspec allows no other union of structs)."""
    if typing.get_origin(t) is typing.Annotated:
        return _nested(t.__origin__, sep)
    if _is_struct(t):
        return sep, (t,)
    origin, args = typing.get_origin(t), typing.get_args(t)
    if origin in (list, set, frozenset) or (origin is tuple and len(args) == 2 and args[1] is Ellipsis):
        return _nested(args[0], "[]" + sep)
    if origin is dict:
        return _nested(args[1], ".<name>" + sep)
    if origin in (typing.Union, types.UnionType):
        found = [_nested(a, sep) for a in args]
        structs = tuple(s for _, group in found for s in group)
        return next((sub for sub, group in found if group), sep), structs
    return sep, ()


def _fields(structs: tuple[type, ...], suffix: str):
    """(struct, its tag or None, field index, field, annotation, mark) of every key of ``structs``, in
    the model's order; the mark ends the key: the tags of the unions it lies in, `` (point)``."""
    for struct in structs:
        config = struct.__struct_config__
        tag = config.tag if isinstance(config.tag, str) else None
        hints = typing.get_type_hints(struct, include_extras=True)
        for i, f in enumerate(msgspec.structs.fields(struct)):
            yield struct, tag, i, f, hints[f.name], suffix + (f" ({tag})" if tag else "")


Home = tuple[str, str]  # (the key path its keys follow, their mark)


def _homes(root: type) -> dict[tuple[type, ...], Home]:
    """Where each struct (or tagged union) of the tree has its keys listed: its shallowest key path,
    the first in field order among equals (so ``shading.*``, not ``objects[].shading.*``)."""
    homes: dict[tuple[type, ...], Home] = {(root,): ("", "")}
    queue = deque([((root,), "", "")])
    while queue:
        structs, prefix, suffix = queue.popleft()
        for _, _, _, f, hint, mark in _fields(structs, suffix):
            sep, sub = _nested(hint)
            if sub and sub not in homes:
                homes[sub] = (prefix + f.encode_name + sep, mark)
                queue.append((sub, *homes[sub]))
    return homes


def key_rows(root: type = model.Scene) -> list[tuple[str, str, str, str]]:
    """(key, type, default, meaning) of every key reachable from ``root``, walked from its types.

    A struct's keys are listed once, under their shallowest key (rows in depth-first order there);
    a key elsewhere of the same struct has "(keys as `shading.*`)" in its type. The keys of a tagged
    union's members carry their tag: ``lights[].color (point)``.
    """
    homes = _homes(root)
    rows: list[tuple[str, str, str, str]] = []

    def section(structs: tuple[type, ...], prefix: str, suffix: str) -> None:
        later = []
        for struct in structs:
            tag = struct.__struct_config__.tag
            if isinstance(tag, str):  # a tagged union's member, even one without keys (outline: none)
                tag_field = struct.__struct_config__.tag_field
                keys = f"the keys marked ({tag})" if struct.__struct_fields__ else "no keys"
                # A union may name the member a mapping without the tag is (outlines: hull).
                default = "when omitted" if getattr(struct, "tag_default", None) == tag else "required"
                rows.append((f"{prefix}{tag_field}{suffix}", tag, default, f"{struct.__name__}: {keys}"))
            section_fields(struct, prefix, suffix, later)
        for args in later:
            section(*args)

    def section_fields(struct: type, prefix: str, suffix: str, later: list) -> None:
        for _, _, _, f, hint, mark in _fields((struct,), suffix):
            type_text, desc = _describe(hint)
            default = _default(f, desc)
            sep, sub = _nested(hint)
            if sub and homes[sub] != (prefix + f.encode_name + sep, mark):
                where = "{}*{}".format(*homes[sub])
                type_text += f" (keys as `{where}`)"
                default = f"see `{where}`" if default == "see below" else default
            elif sub:
                later.append((sub, *homes[sub]))
            rows.append((f"{prefix}{f.encode_name}{mark}", type_text, default, desc))

    section((root,), "", "")
    return rows


def key_table(root: type = model.Scene, prefix: str = "") -> str:
    """The rows (those whose key starts with ``prefix``) as the Markdown table of the README and of
    ``lighthouse keys``."""
    lines = ["| key | type | default | meaning |", "| --- | --- | --- | --- |"]
    lines += [f"| `{k}` | {t} | {d} | {m} |" for k, t, d, m in key_rows(root) if k.startswith(prefix)]
    return "\n".join(lines)
