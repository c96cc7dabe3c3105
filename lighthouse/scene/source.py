"""YAML read with its node marks, and the one helper that formats every location.

PyYAML's safe constructor drops the marks, so the document is composed into nodes first and
walked here into plain data plus a table from key path to (line, col) of the value and of the key.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import yaml

from lighthouse import limits
from lighthouse.errors import SceneError

KeyPath = tuple  # of str | int


def format_path(path: KeyPath) -> str:
    """('lights', 0, 'type') -> 'lights[0].type'."""
    out = ""
    for part in path:
        out += f"[{part}]" if isinstance(part, int) else (f".{part}" if out else str(part))
    return out


@dataclass
class Source:
    """Where a scene's values came from: file name and a mark per key path."""

    name: str
    values: dict = field(default_factory=dict)  # path -> (line, col) of the value node
    keys: dict = field(default_factory=dict)  # path -> (line, col) of the mapping key

    def where(self, path: KeyPath, at_key: bool = False) -> str:
        table = self.keys if at_key else self.values
        p = tuple(path)
        while p not in table and p not in self.values and p:
            p = p[:-1]
        mark = table.get(p) or self.values.get(p)
        if isinstance(mark, str):  # a value given on the command line (--set)
            return mark
        return f"{self.name}:{mark[0]}:{mark[1]}" if mark else self.name

    def error(self, path: KeyPath, message: str, at_key: bool = False) -> SceneError:
        loc = self.where(path, at_key)
        prefix = f"{format_path(path)}: " if path else ""
        line = col = None
        table = self.keys if at_key else self.values
        p = tuple(path)
        while p not in table and p not in self.values and p:
            p = p[:-1]
        mark = table.get(p) or self.values.get(p)
        if isinstance(mark, tuple):
            line, col = mark
        return SceneError(
            f"{loc}: {prefix}{message}", path=self.name, line=line, col=col, key=format_path(path) or None
        )


class _Bounded:
    """Composes with bounds (limits.py): nesting depth, node count and alias references are counted
    as the document is composed, so a hostile one fails at its mark instead of exhausting the stack.
    Mixed into both loaders below, ahead of the parser, so that composing is always this Python
    composer (libyaml's own composer recurses in C, unbounded); only the events come from C."""

    def __init__(self, stream) -> None:
        super().__init__(stream)
        self._depth = self._nodes = self._aliases = 0

    def compose_node(self, parent, index):
        if self.check_event(yaml.AliasEvent):
            self._aliases += 1
            if self._aliases > limits.MAX_YAML_ALIASES:
                raise self._limit(f"more than {limits.MAX_YAML_ALIASES} alias references (the limit)")
        else:
            self._nodes += 1
            if self._nodes > limits.MAX_YAML_NODES:
                raise self._limit(f"more than {limits.MAX_YAML_NODES} values (the limit)")
        self._depth += 1
        try:
            if self._depth > limits.MAX_YAML_DEPTH:
                raise self._limit(f"nested deeper than {limits.MAX_YAML_DEPTH} levels (the limit)")
            return super().compose_node(parent, index)
        finally:
            self._depth -= 1

    def _limit(self, problem: str) -> yaml.MarkedYAMLError:
        return yaml.composer.ComposerError(None, None, problem, self.peek_event().start_mark)


class _PyLoader(_Bounded, yaml.SafeLoader):
    """PyYAML's pure-Python scanner and parser (where libyaml is not built in)."""


def _c_loader():
    """libyaml's scanner and parser (8x faster on a scene file, measured: 0.13 ms against 1.1 ms)
    under the Python composer and SafeLoader's constructor and resolver; None without libyaml."""
    try:
        from yaml import _yaml
    except ImportError:
        return None

    class _CLoader(
        _Bounded,
        yaml.composer.Composer,
        _yaml.CParser,
        yaml.constructor.SafeConstructor,
        yaml.resolver.Resolver,
    ):
        def __init__(self, stream) -> None:
            _yaml.CParser.__init__(self, stream)
            yaml.composer.Composer.__init__(self)
            yaml.constructor.SafeConstructor.__init__(self)
            yaml.resolver.Resolver.__init__(self)
            self._depth = self._nodes = self._aliases = 0

        # SafeLoader's resolvers, with the float one below (a class of its own: CParser has none)
        yaml_implicit_resolvers = yaml.SafeLoader.yaml_implicit_resolvers

    return _CLoader


# PyYAML resolves plain scalars by YAML 1.1, where 1e-4 (no dot) is a string; scene files mean the
# number, as YAML 1.2 and JSON read it.
_PyLoader.add_implicit_resolver(
    "tag:yaml.org,2002:float",
    re.compile(r"^[-+]?(?:[0-9][0-9_]*)(?:\.[0-9_]*)?[eE][-+]?[0-9]+$"),
    list("-+0123456789"),
)
_CLoader = _c_loader()
if _CLoader is not None:
    _CLoader.yaml_implicit_resolvers = _PyLoader.yaml_implicit_resolvers  # the same, float included
LOADERS = {"c": _CLoader, "python": _PyLoader}  # the C one where there is one (tests run both)


def _mark(node: yaml.Node) -> tuple[int, int]:
    return node.start_mark.line + 1, node.start_mark.column + 1


_PLAIN_TAGS = {"tag:yaml.org,2002:map", "tag:yaml.org,2002:seq"}


class _Budget:
    """Nodes left to walk: aliases are expanded here, so an alias bomb spends it (limits.py)."""

    def __init__(self) -> None:
        self.left = limits.MAX_YAML_NODES

    def spend(self, node: yaml.Node) -> None:
        self.left -= 1
        if self.left < 0:
            raise yaml.composer.ComposerError(
                None,
                None,
                f"more than {limits.MAX_YAML_NODES} values once aliases are expanded (the limit)",
                node.start_mark,
            )


def _walk(loader, node: yaml.Node, path: KeyPath, src: Source, budget: _Budget) -> Any:
    budget.spend(node)
    if (
        not path
        or not isinstance(path[-1], int)
        or path[-1] < limits.MARKED_LIST_ITEMS
        or not isinstance(node, yaml.ScalarNode)
    ):
        # Past the first items, a list's scalars share their list's mark (a mark per item of a
        # huge list was most of its memory); errors about such an item point at its list.
        src.values[path] = _mark(node)
    if isinstance(node, (yaml.MappingNode, yaml.SequenceNode)) and node.tag not in _PLAIN_TAGS:
        raise src.error(path, f"unsupported YAML tag {node.tag} (only plain mappings, lists and scalars)")
    if isinstance(node, yaml.MappingNode):
        out: dict = {}
        for key_node, value_node in node.value:
            key = loader.construct_object(key_node, deep=True)
            if not isinstance(key, str):
                raise src.error(path, f"keys must be strings, got {limits.cut(repr(key))}")
            if key in out:
                raise SceneError(
                    f"{src.name}:{_mark(key_node)[0]}:{_mark(key_node)[1]}: "
                    f"{format_path(path + (key,))}: duplicate key"
                )
            src.keys[path + (key,)] = _mark(key_node)
            out[key] = _walk(loader, value_node, path + (key,), src, budget)
        return out
    if isinstance(node, yaml.SequenceNode):
        return [_walk(loader, n, path + (i,), src, budget) for i, n in enumerate(node.value)]
    try:
        value = loader.construct_object(node, deep=True)
    except ValueError:  # an integer of more than 4300 digits: Python's own bound on int('...')
        raise src.error(path, f"expected a number within float32, got {limits.cut(node.value)}") from None
    if isinstance(value, float) and not math.isfinite(value):
        raise src.error(path, f"expected a finite number, got {limits.cut(node.value)}")
    return value


def parse_yaml(
    text: str, name: str, src: Source | None = None, root: KeyPath = (), loader_class=None
) -> tuple[Any, Source]:
    """Parse YAML text (safe tags only) into plain data and its marks, under ``root``;
    ``loader_class``: one of LOADERS (default: the C one where libyaml is built in). A document the
    C parser refuses is parsed again by the Python one, whose error is the one reported: libyaml
    words its errors otherwise ("did not find expected key"), and the errors are the same either
    way (tests/scene/test_yaml_loaders.py)."""
    if loader_class is None and _CLoader is not None:
        try:
            # marks it wrote before refusing are the same paths and places the Python parser writes
            return _parse(text, name, src, root, _CLoader)
        except Exception:
            pass
    return _parse(text, name, src, root, loader_class or _PyLoader)


def _parse(text: str, name: str, src: Source | None, root: KeyPath, loader_class) -> tuple[Any, Source]:
    src = src or Source(name)
    loader = None
    try:
        loader = loader_class(text)  # the reader checks every character here: inside the try
        node = loader.get_single_node()
        if node is None:
            return None, src
        return _walk(loader, node, root, src, _Budget()), src
    except yaml.reader.ReaderError as exc:
        line = text.count("\n", 0, exc.position) + 1
        col = exc.position - (text.rfind("\n", 0, exc.position) + 1) + 1
        raise SceneError(
            f"{name}:{line}:{col}: invalid YAML: control character #x{exc.character:04x} is not allowed",
            path=name,
            line=line,
            col=col,
        ) from None
    except yaml.MarkedYAMLError as exc:
        mark = exc.problem_mark or exc.context_mark
        where = f"{name}:{mark.line + 1}:{mark.column + 1}" if mark else name
        raise SceneError(
            f"{where}: invalid YAML: {limits.cut(str(exc.problem or exc.context), 200)}",
            path=name,
            line=mark.line + 1 if mark else None,
            col=mark.column + 1 if mark else None,
        ) from None
    except yaml.YAMLError as exc:
        raise SceneError(f"{name}: invalid YAML: {limits.cut(str(exc).splitlines()[0], 200)}") from None
    except RecursionError:  # not reached within MAX_YAML_DEPTH; a last guard for the constructor
        raise SceneError(f"{name}: invalid YAML: nested too deep") from None
    finally:
        if loader is not None:
            loader.dispose()


def read_yaml(path: Path) -> tuple[Any, Source]:
    limits.check_regular_file(path)  # before opening: a FIFO would block, /dev/zero never end
    try:
        with open(path, "rb") as f:
            data = f.read(limits.MAX_SCENE_BYTES + 1)  # the file may have grown since the check
        if len(data) > limits.MAX_SCENE_BYTES:
            raise SceneError(f"{path}: cannot read scene: over the limit of {limits.MAX_SCENE_BYTES} bytes")
        text = data.decode("utf-8")
    except (OSError, UnicodeDecodeError) as exc:
        raise SceneError(f"{path}: cannot read scene: {getattr(exc, 'strerror', None) or exc}") from None
    return parse_yaml(text, str(path))
