"""``--set key.path=value``: edits to the plain scene data before it is validated.

Paths are the ones errors print (``objects[0].material.ks``); a list item may also be named by its
``name`` (``objects.banzai.scale``). Values are YAML (``[256, 256]``, ``phong``, ``0.2``).
"""

from __future__ import annotations

import re
from typing import Any

from lighthouse.errors import SceneError
from lighthouse.limits import cut
from lighthouse.scene.source import KeyPath, Source, format_path, parse_yaml

# Indices are ASCII digits, at most 18 (str.isdigit takes '¹', which int() refuses, and int() refuses
# more than 4300 digits): both were internal errors.
_SEGMENT = re.compile(r"([^.\[\]]+)|\[([0-9]{1,18})\]")
_INDEX = re.compile(r"[0-9]{1,18}")


def parse_key_path(text: str) -> tuple:
    """'objects[0].material.ks' -> ('objects', 0, 'material', 'ks'); digits alone are indices."""
    if not text or not re.fullmatch(r"[^.\[\]]+(\.[^.\[\]]+|\[[0-9]{1,18}\])*", text):
        example = "shading.model or objects[0].material.ks"
        raise SceneError(f"--set {cut(text)}: expected a key path like {example}")
    parts: list = []
    for m in _SEGMENT.finditer(text):
        name, index = m.groups()
        parts.append(int(index) if index is not None else (int(name) if _INDEX.fullmatch(name) else name))
    return tuple(parts)


def split_assignment(text: str) -> tuple[str, str]:
    key, sep, value = text.partition("=")
    if not sep:
        raise SceneError(f"--set {cut(text)}: expected key.path=value")
    return key.strip(), value


def _no_item(items: list, name: str) -> str:
    """``has no item named 'bal'``, with the nearest name the list's items have (difflib, as every
    other unknown name here), or the names there are where none is near."""
    import difflib

    names = [item["name"] for item in items if isinstance(item, dict) and isinstance(item.get("name"), str)]
    near = difflib.get_close_matches(name, names, n=1)
    if near:
        hint = f" (did you mean '{cut(near[0])}'?)"
    elif names:
        shown = ", ".join(repr(cut(n)) for n in names[:8]) + (", ..." if len(names) > 8 else "")
        hint = f" (its items are named {shown})"
    else:
        hint = " (none of its items has a name: give an index, [0])"
    return f"has no item named '{cut(name)}'{hint}"


def _resolve_names(data: Any, path: tuple, label: str) -> KeyPath:
    """Replace list-item names by their indices, checking the path walks through the data."""
    out: list = []
    node = data
    for i, part in enumerate(path):
        last = i == len(path) - 1
        if isinstance(node, list):
            if isinstance(part, str):
                idx = next(
                    (j for j, item in enumerate(node) if isinstance(item, dict) and item.get("name") == part),
                    None,
                )
                if idx is None:
                    raise SceneError(f"{label}: {format_path(tuple(out))} {_no_item(node, part)}")
                part = idx
            elif not 0 <= part < len(node):
                raise SceneError(f"{label}: {format_path(tuple(out))} has {len(node)} items, no [{part}]")
        elif isinstance(node, dict) or node is None:
            if isinstance(part, int):
                raise SceneError(f"{label}: {format_path(tuple(out))} is not a list")
        else:
            raise SceneError(f"{label}: {format_path(tuple(out))} is not a mapping or list")
        out.append(part)
        if not last:
            node = node[part] if isinstance(node, list) else (node or {}).get(part)
    return tuple(out)


def apply_overrides(data: Any, assignments, src: Source) -> Any:
    """Apply each ``key.path=value`` to ``data`` in order; errors name the option they came from.

    An assignment is a string (from --set) or an (option, string) pair, e.g. ("--vary", "k=v").
    """
    if not assignments:
        return data
    data = data if isinstance(data, dict) else {}
    for item in assignments:
        option, text = item if isinstance(item, tuple) else ("--set", item)
        key, raw = split_assignment(text)
        label = f"{option} {key}"
        path = _resolve_names(data, parse_key_path(key), label)
        value, marks = parse_yaml(raw, label, Source(label), root=path)
        _assign(data, src, path, value, marks.values, marks.keys, label)
    return data


def _assign(data: dict, src: Source, path: KeyPath, value: Any, values, keys, label) -> None:
    """``value`` set at ``path`` (its names resolved), its marks (the paths ``values`` and ``keys``,
    marked ``label``) replacing the file's there."""
    # Marks of an override's value point at the option, not at a line of the file.
    for table in (src.values, src.keys):
        for p in [p for p in table if p[: len(path)] == path]:
            del table[p]
    src.values.update(dict.fromkeys(values, label))
    src.keys.update(dict.fromkeys(keys, label))
    src.keys[path] = label
    # Keys of mappings the override creates are the option's too (values stay as written:
    # what counts as written in the scene is read from them).
    for k in range(1, len(path)):
        if path[:k] not in src.values and path[:k] not in src.keys:
            src.keys[path[:k]] = label
    node = data
    for part in path[:-1]:
        if isinstance(node, dict) and node.get(part) is None:
            node[part] = {}
        node = node[part]
    node[path[-1]] = value


def resolve_key(data: Any, text: str, label: str) -> KeyPath:
    """A key path as --set reads it (``objects.arm.rotate``), its list items' names resolved to
    indices in ``data``; errors begin with ``label``."""
    return _resolve_names(data, parse_key_path(text), label)


def assign_value(data: dict, src: Source, path: KeyPath, value: Any, value_mark, key_mark) -> None:
    """An override of a value already parsed (an animated key's value at a frame) at the resolved
    ``path``, as --set applies one; errors about it point at ``value_mark`` and ``key_mark`` (each a
    (line, col) of the scene file or a label)."""
    _assign(data, src, path, value, (path,), (), value_mark)
    src.keys[path] = key_mark
