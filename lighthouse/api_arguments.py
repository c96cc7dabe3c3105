"""The Python API's arguments checked before any work (issue #22): each bad value is an
``ArgumentError`` naming the argument, never a RecursionError, a KeyError or a render started.

A dict scene, ``set=`` values and ``vary=`` values are copied here into the plain data a YAML file
gives (mappings with string keys, lists, strings, finite numbers, booleans, None) under the YAML
reader's bounds (limits.MAX_YAML_DEPTH, MAX_YAML_NODES), walked with a stack: a dict 5000 deep or
one that holds itself is refused at its key path, as a file that deep is at its line.
"""

from __future__ import annotations

import math
import numbers
import os
import re
from collections.abc import Iterable, Mapping
from pathlib import Path
from typing import Any

import numpy as np

from lighthouse import limits
from lighthouse.errors import ArgumentError
from lighthouse.limits import FLOAT32_MAX, cut, string_problem

PLAIN = "a mapping with string keys, a list, a string, a number, True/False or None"
# What YAML's reader refuses in a file (yaml.reader.Reader.NON_PRINTABLE): refused in a dict's
# strings too, so a dict scene takes the strings a scene file can hold.
_NON_PRINTABLE = re.compile("[^\x09\x0a\x0d\x20-\x7e\x85\xa0-\ud7ff\ue000-\ufffd\U00010000-\U0010ffff]")
_CLOSE = object()  # on the walk's stack: every item of the container above is copied


def shown(value: Any) -> str:
    """``value`` as a message quotes it: its repr, cut; an integer too long to print by its size
    (str() of one over 4300 digits raises), an object whose repr fails by its type."""
    if isinstance(value, int) and not isinstance(value, bool) and value.bit_length() > 256:
        return f"an integer of {value.bit_length()} bits"
    try:
        return cut(repr(value))
    except Exception:  # a user's __repr__ may fail: the message must not
        return f"a {type(value).__name__}"


def _kind(value: Any) -> str:
    return f"{type(value).__name__} {shown(value)}"


class PlainData:
    """Copies values into plain data, counting every value and key against one budget (a call's
    ``set=`` values share it, as a file's values do). ``marks``: a Source whose tables get every
    key path copied (a dict scene's, as its file's would)."""

    def __init__(self, argument: str, marks=None) -> None:
        self.argument, self.marks, self.left = argument, marks, limits.MAX_YAML_NODES

    def error(self, path: tuple, problem: str) -> ArgumentError:
        from lighthouse.scene.source import format_path

        where = format_path(path)  # the whole path is ``key``; the message quotes it cut
        return ArgumentError(
            self.argument, f"{cut(where)}: {problem}" if where else problem, key=where or None
        )

    def _spend(self, count: int, path: tuple) -> None:
        self.left -= count
        if self.left < 0:
            raise self.error(path, f"more than {limits.MAX_YAML_NODES} values (the limit, as a YAML file's)")

    def copy(self, value: Any, root: tuple = ()) -> Any:
        """``value`` copied (tuples as lists, NumPy numbers and arrays as Python's) at ``root``."""
        out: list = [None]
        open_ids: set[int] = set()
        kept: list = []  # NumPy arrays' lists, alive while open: an id is not reused under the walk
        stack: list = [(value, out, 0, root)]
        while stack:
            node, into, slot, path = stack.pop()
            if node is _CLOSE:
                open_ids.discard(into)
                continue
            self._spend(1, path)
            if len(path) - len(root) >= limits.MAX_YAML_DEPTH:  # the root is level 1, as YAML counts
                raise self.error(path, f"nested deeper than {limits.MAX_YAML_DEPTH} levels (the limit)")
            node = self._numpy(node, path, kept)
            if isinstance(node, (Mapping, list, tuple)):
                if id(node) in open_ids:
                    raise self.error(path, "holds itself (a cycle): a scene is a tree of plain data")
                open_ids.add(id(node))
                stack.append((_CLOSE, id(node), None, None))
                into[slot] = self._container(node, path, stack)
            else:
                into[slot] = self._scalar(node, path)
            if self.marks is not None:
                self.marks.values[path] = "<dict>"
        return out[0]

    def _numpy(self, node: Any, path: tuple, kept: list) -> Any:
        if isinstance(node, np.generic):
            return node.item()
        if isinstance(node, np.ndarray):
            self._spend(node.size, path)  # before the list is made: the array's values, counted
            self.left += node.size  # counted again as the walk meets them
            kept.append(node.tolist())
            return kept[-1]
        return node

    def _container(self, node, path: tuple, stack: list):
        self._spend(len(node), path)  # before materialising anything of a huge container
        self.left += len(node)
        if isinstance(node, Mapping):
            items = list(node.items())
            for key, _ in items:
                self._spend(1, path)  # a key is a value of the budget, as in a YAML file
                if not isinstance(key, str):
                    raise self.error(path, f"keys must be strings, got {_kind(key)}")
                self._text(key, path + (key,))
                if self.marks is not None:
                    self.marks.keys[path + (key,)] = "<dict>"
            copied: dict | list = dict.fromkeys(k for k, _ in items)  # the keys in their order
            stack.extend((v, copied, k, path + (k,)) for k, v in reversed(items))
        else:
            copied = [None] * len(node)
            stack.extend((v, copied, i, path + (i,)) for i, v in reversed(list(enumerate(node))))
        return copied

    def _scalar(self, node: Any, path: tuple) -> Any:
        if node is None or isinstance(node, bool):
            return node
        if isinstance(node, int):
            if abs(node) > FLOAT32_MAX:  # no key takes it; printing it may be impossible (4300 digits)
                raise self.error(path, f"{shown(node)} is beyond float32's finite range (±{FLOAT32_MAX:.3g})")
            return int(node)
        if isinstance(node, float):
            if not math.isfinite(node):
                raise self.error(path, f"expected a finite number, got {node}")
            return float(node)
        if isinstance(node, str):
            self._text(node, path)
            return str.__str__(node)  # a str subclass (an enum's) as its text
        raise self.error(path, f"{_kind(node)} is not plain data ({PLAIN})")

    def _text(self, text: str, path: tuple) -> None:
        bad = _NON_PRINTABLE.search(text)
        if bad:
            raise self.error(path, f"control character #x{ord(bad.group()):04x} is not allowed")


def key_path(argument: str, key: Any) -> str:
    """A key path given as a mapping's key (``set=``, ``vary=``): a string without '=' (the
    assignment would split there); the path's own syntax is checked as --set's."""
    if not isinstance(key, str):
        raise ArgumentError(argument, f"keys are key paths (strings like shading.model), got {_kind(key)}")
    if "=" in key or _NON_PRINTABLE.search(key):
        raise ArgumentError(argument, f"{shown(key)} is not a key path (like objects[0].material.ks)")
    return key


def items_of(argument: str, value: Any, what: str) -> list:
    """An iterable argument's items (not a string, which iterates by character), bounded."""
    if isinstance(value, (str, bytes, Mapping)) or not isinstance(value, Iterable):
        raise ArgumentError(argument, f"{what}, not {_kind(value)}")
    out = []
    for item in value:
        out.append(item)
        if len(out) > limits.MAX_YAML_NODES:
            raise ArgumentError(argument, f"more than {limits.MAX_YAML_NODES} items (the limit)")
    return out


def whole(argument: str, value: Any, what: str, low: int, high: int, why: str = "") -> int:
    """An integer argument in [low, high]: an int (or a float of a whole number), not a bool;
    ``why``: the reason for the high bound, said when it is passed."""
    ok = isinstance(value, numbers.Integral) or (
        isinstance(value, numbers.Real) and math.isfinite(value) and float(value).is_integer()
    )
    if isinstance(value, (bool, np.bool_)) or not ok:
        raise ArgumentError(argument, f"{what}, not {_kind(value)}")
    number = int(value)
    if number < low:
        raise ArgumentError(argument, f"{shown(number)} is below {low}")
    if number > high:
        raise ArgumentError(argument, f"{shown(number)} is above {high}{why}")
    return number


def size(value: Any) -> tuple[int, int] | None:
    """``size=`` as (width, height), each a whole number of pixels >= 1; the memory a render of it
    takes is the scene's check (render.size), as for the file's own size."""
    if value is None:
        return None
    what = "a (width, height) pair of whole numbers of pixels"
    if isinstance(value, (str, bytes, Mapping)) or not hasattr(value, "__len__") or len(value) != 2:
        raise ArgumentError("size", f"{what}, not {_kind(value)}")
    w, h = (whole("size", v, what, 1, 2**31 - 1, " (an image's sides are 32-bit in GL)") for v in value)
    return w, h


def seconds(value: Any) -> float | None:
    """``time=``: a finite number of seconds within float32 (the shaders' u_time)."""
    if value is None:
        return None
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, numbers.Real):
        raise ArgumentError("time", f"a number of seconds, not {_kind(value)}")
    try:
        number = float(value)
    except OverflowError:
        number = math.inf
    if not math.isfinite(number) or abs(number) > FLOAT32_MAX:
        raise ArgumentError("time", f"{shown(value)}: expected a finite number of seconds (within float32)")
    return number


def frame(value: Any) -> int | None:
    """``frame=``: a frame number the shaders' u_frame (an int32) holds."""
    if value is None:
        return None
    from lighthouse.jobs.sequence import MAX_FRAME_NUMBER

    low, high = -MAX_FRAME_NUMBER - 1, MAX_FRAME_NUMBER
    return whole("frame", value, "a whole frame number", low, high, " (the shaders' u_frame is 32-bit)")


def backend(value: Any) -> str | None:
    """``backend=``: None (auto) or one of the context factory's names."""
    from lighthouse.gpu.context import BACKENDS

    if value is not None and (not isinstance(value, str) or value.lower() not in BACKENDS):
        raise ArgumentError("backend", f"{shown(value)} is not one of {', '.join(BACKENDS)}")
    return value


def flag(argument: str, value: Any) -> bool:
    if not isinstance(value, (bool, np.bool_)):
        raise ArgumentError(argument, f"True or False, not {_kind(value)}")
    return bool(value)


def path_text(argument: str, value: Any, what: str = "a path (a str or a pathlib.Path)") -> Path:
    """A path argument: a str or os.PathLike naming a str path, with no NUL, at most
    limits.MAX_PATH_CHARS long."""
    try:
        text = os.fspath(value)
    except TypeError:
        text = None
    if not isinstance(text, str):
        raise ArgumentError(argument, f"{what}, not {_kind(value)}")
    problem = string_problem(text)
    if problem:
        raise ArgumentError(argument, f"{cut(repr(text))}: {problem}")
    return Path(text)


def folder(argument: str, value: Any) -> Path:
    """A path argument naming an existing folder."""
    path = path_text(argument, value, "a folder's path (a str or a pathlib.Path)")
    try:
        ok = path.is_dir()
    except OSError:
        ok = False
    if not ok:
        raise ArgumentError(argument, f"{cut(repr(str(path)))} is not an existing folder")
    return path
