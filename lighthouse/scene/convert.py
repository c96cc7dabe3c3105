"""Plain YAML data to the typed model, with msgspec's errors rewritten into located one-liners."""

from __future__ import annotations

import difflib
import re
from typing import Any

import msgspec

from lighthouse.limits import cut
from lighthouse.scene import model
from lighthouse.scene.source import KeyPath, Source

_AT = re.compile(r"^(?P<msg>.*?)(?: - at `\$(?P<path>[^`]*)`)?$", re.S)
_PART = re.compile(r"\.([^.\[]+)|\[(\d+)\]")
_TYPE_WORDS = {
    "float": "a number",
    "int": "an integer",
    "str": "a string",
    "array": "a list",
    "object": "a mapping",
    "bool": "true or false",
    "null": "null",
}


def _model_choices() -> dict[str, tuple[str, ...]]:
    """Choices of every enumerated key, by key name, walked from the model's own types: each
    ``Literal`` field and each tagged union's tag (a light's ``type``, an outline's ``method``).
    The names mean the same wherever they appear; nothing here re-lists a vocabulary."""
    import types
    import typing

    out: dict[str, tuple[str, ...]] = {}
    seen: set[type] = set()

    def add(name: str, values) -> None:
        out[name] = tuple(dict.fromkeys(out.get(name, ()) + tuple(values)))

    def walk(name: str, t) -> None:
        origin, args = typing.get_origin(t), typing.get_args(t)
        if origin is typing.Annotated:
            walk(name, args[0])
        elif origin is typing.Literal:
            add(name, args)
        elif isinstance(t, type) and issubclass(t, msgspec.Struct):
            visit(t)
        elif origin in (typing.Union, types.UnionType):
            members = [a for a in args if a is not type(None)]
            plain = [a for a in members if typing.get_origin(_bare(a)) is not typing.Literal]
            for a in plain if len(plain) < len(members) else members:
                walk(name, a)  # a Literal beside other types (detail: int or auto) is no enum
        elif origin in (list, tuple, dict):
            for a in args:
                walk(name, a)

    def visit(struct: type) -> None:
        if struct in seen:
            return
        seen.add(struct)
        config = struct.__struct_config__
        if isinstance(config.tag, str):
            add(config.tag_field, (config.tag,))
        for field, hint in typing.get_type_hints(struct, include_extras=True).items():
            walk(field, hint)

    visit(model.Scene)
    return out


def _bare(t):
    import typing

    while typing.get_origin(t) is typing.Annotated:
        t = typing.get_args(t)[0]
    return t


CHOICES: dict[str, tuple[str, ...]] = _model_choices()


EXPECTED = {"detail": "an integer from 0 to 512, or auto"}


def _parse_path(text: str) -> KeyPath:
    return tuple(
        m.group(1) if m.group(1) is not None else int(m.group(2)) for m in _PART.finditer(text or "")
    )


def _lookup(data: Any, path: KeyPath) -> Any:
    for part in path:
        try:
            data = data[part]
        except (KeyError, IndexError, TypeError):
            return None
    return data


def _show(value: Any) -> str:
    if isinstance(value, str):
        return cut(repr(value))  # a hostile value may be megabytes long
    if isinstance(value, bool):
        return "true" if value else "false"
    if value is None:
        return "null"
    if isinstance(value, dict):
        return "a mapping"
    return cut(str(value))


def _struct_at(path: KeyPath, root_type: type, data: Any):
    """The msgspec StructType at ``path`` (a tagged union's member picked by the data's tag), or None."""
    import msgspec.inspect as mi  # only on the error path

    def unwrap(t: Any, here: Any) -> Any:
        while True:
            if isinstance(t, mi.Metadata):
                t = t.type
            elif isinstance(t, (mi.ListType, mi.TupleType)) and not isinstance(t, mi.VarTupleType):
                return t
            elif isinstance(t, mi.UnionType):
                structs = [u for u in t.types if isinstance(u, mi.StructType)]
                # Each member names its own tag field (lights: type, outlines: method).
                tagged = isinstance(here, dict)
                match = (
                    [u for u in structs if tagged and u.tag_field and here.get(u.tag_field) == u.tag]
                    or structs
                    or [u for u in t.types if not isinstance(u, mi.NoneType)]
                )
                if not match:
                    return t
                t = match[0]
            else:
                return t

    t = unwrap(mi.type_info(root_type), data)
    for part in path:
        data = _lookup(data, (part,))
        if isinstance(part, int):
            t = unwrap(t.item_type, data) if isinstance(t, mi.ListType) else None
        elif isinstance(t, mi.StructType):
            t = unwrap(next((f.type for f in t.fields if f.name == part), None), data)
        else:
            return None
    return t if isinstance(t, mi.StructType) else None


def _unknown_tail(key: str, path: KeyPath, root_type: type, data: Any) -> str:
    """What follows "unknown key 'x'": a close match, else a tagged member's keys, else the valid keys."""
    t = _struct_at(path, root_type, data)
    valid = [f.name for f in t.fields] if t is not None else []
    hint = difflib.get_close_matches(key, valid, n=1)
    if hint:
        return f" (did you mean '{hint[0]}'?)"
    if t is not None and t.tag_field == "method":  # an outline: its keys depend on its method
        have = f"have: {', '.join(valid)}" if valid else "have no keys"
        return f" ({t.tag} outlines {have})"
    return f"; valid keys: {', '.join(valid)}" if valid else ""


def _rewrite(msg: str, path: KeyPath, data: Any, root_type: type) -> tuple[KeyPath, str, bool]:
    """(path, message, located at the key) for one msgspec message."""
    m = re.match(r"Object contains unknown field `(.+)`", msg)
    if m:
        key = m.group(1)
        return path + (key,), f"unknown key '{cut(key)}'{_unknown_tail(key, path, root_type, data)}", True
    m = re.match(r"Object missing required field `(.+)`", msg)
    if m:
        return path, f"missing required key '{m.group(1)}'", False
    value = _lookup(data, path)
    if msg.startswith(("Invalid value", "Invalid enum value")) and path and path[-1] in CHOICES:
        choices = CHOICES[path[-1]]
        hint = difflib.get_close_matches(str(value), choices, n=1)
        tail = f" (did you mean '{hint[0]}'?)" if hint else ""
        return path, f"{_show(value)} is not one of {', '.join(choices)}{tail}", False
    text = re.sub(
        r"`([^`]+)`", lambda t: " or ".join(_TYPE_WORDS.get(w, w) for w in t.group(1).split(" | ")), msg
    )
    text = re.sub(r"(\d+\.\d*?)0+\b", r"\1", text).replace(".0 ", " ")
    text = re.sub(r"\.(?=$|,)", "", text)
    text = text[0].lower() + text[1:]
    if path and path[-1] in EXPECTED:  # a key whose type msgspec can only spell generically
        text = f"expected {EXPECTED[path[-1]]}"
    text = text.split(", got")[0] + f", got {_show(value)}"
    return path, text, False


def convert(data: Any, target: type, src: Source, root: KeyPath = ()) -> Any:
    """Validate ``data`` (found at ``root`` in the scene) into ``target``, or raise a located SceneError."""
    try:
        return msgspec.convert(data, target)
    except msgspec.ValidationError as exc:
        m = _AT.match(str(exc))
        rel = _parse_path(m.group("path"))
        path, text, at_key = _rewrite(m.group("msg"), rel, data, target)
        raise src.error(root + path, text, at_key=at_key) from None
