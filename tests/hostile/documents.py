"""One place of a JSON-like document changed: what the generators of malformed glTF files and
merge parts break, field by field."""

from __future__ import annotations

import copy

REMOVED = object()  # as a new value: the key (or item) is deleted


def set_in(doc, path, value) -> None:
    """``doc`` changed in place: the place ``path`` (keys and indices) set to ``value``, or
    removed where ``value`` is REMOVED."""
    parent = doc
    for key in path[:-1]:
        parent = parent[key]
    if value is REMOVED:
        del parent[path[-1]]
    else:
        parent[path[-1]] = value


def with_value(doc, path, value):
    """A deep copy of ``doc`` with ``set_in`` applied."""
    doc = copy.deepcopy(doc)
    set_in(doc, path, value)
    return doc
