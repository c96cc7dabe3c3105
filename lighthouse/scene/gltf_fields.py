"""A glTF document's fields read by the glTF 2.0 schema's kinds (an object, a string, an integer
in a range, a number within float32, n numbers, one of an enum, an index into an array), each
failure one SceneError naming the file and the field's path (``accessors[3].count``)."""

from __future__ import annotations

import json

from lighthouse import limits
from lighthouse.errors import SceneError

F32 = limits.FLOAT32_MAX


def got(value) -> str:
    """A JSON value as a message quotes it."""
    if value is None or isinstance(value, bool):
        return json.dumps(value)
    if isinstance(value, str):
        return repr(limits.cut(value))
    if isinstance(value, int):
        return limits.cut(str(value))
    if isinstance(value, float):
        return f"{value:g}"
    return f"a list of {len(value)}" if isinstance(value, list) else "an object"


def is_number(v) -> bool:
    # JSON's true and false are Python bools, an int subclass. An integer past 64 bits is a Python
    # int numpy cannot take (trimesh's np.degrees of a yfov of 2**64 fails): written as 1.8e19 it is
    # a float, and fine.
    return type(v) is float or (type(v) is int and -(2**63) <= v < 2**63)


POSITIVE = limits.FLOAT32_TINY  # a lower bound that reads as "greater than 0"


def expected_range(what: str, lo: float, hi: float) -> str:
    if lo == -F32 and hi == F32:
        return f"{what} within float32 (±{F32:.3g})"
    if hi == F32:
        return f"{what} greater than 0" if lo == POSITIVE else f"{what} of at least {lo:g}"
    return f"{what} from {lo:g} to {hi:g}"


def byte_size(n: int) -> str:
    return f"{n / 2**30:g} GiB" if n % 2**30 == 0 else f"{n} bytes ({n / 2**30:.3g} GiB)"


def _where(at: str, key: str | int) -> str:
    """A field's path: ``accessors[3].count``, ``nodes[0].matrix[5]``, ``scene`` at the top."""
    if isinstance(key, int):
        return f"{at}[{key}]"
    return f"{at}.{key}" if at else key


class Doc:
    """The document being checked, the field getters of the schema's kinds, and the one way a
    failure names its field."""

    def __init__(self, doc: dict, shown: str) -> None:
        self.doc, self.shown = doc, shown
        self._arrays: dict[str, list[dict]] = {}

    def error(self, where: str, text: str) -> SceneError:
        return SceneError(f"mesh file {self.shown}: {where}: {text}")

    def items(self, key: str) -> list[dict]:
        """A top-level array of objects ([] where absent), each with a string name."""
        if key not in self._arrays:
            value = self.doc.get(key, [])
            if not isinstance(value, list):
                raise self.error(key, f"expected a list of objects, got {got(value)}")
            for i, item in enumerate(value):
                if not isinstance(item, dict):
                    raise self.error(f"{key}[{i}]", f"expected an object, got {got(item)}")
                self.string(item, "name", f"{key}[{i}]")
                self.obj(item, "extensions", f"{key}[{i}]")  # trimesh calls its .items()
            self._arrays[key] = value
        return self._arrays[key]

    def value(self, obj, key, at: str, ok, expected, required=False, default=None):
        """``obj[key]`` where ``ok`` holds of it (``key``: a name, or a list's place), else the error
        naming the field and what was ``expected`` (a string, or a function making it: a file of
        100 000 nodes asks a million times); ``default`` where it is absent and not ``required``."""
        if isinstance(obj, dict) and key not in obj:
            if required:
                raise self.error(_where(at, key), "missing (glTF 2.0 requires it)")
            return default
        if not ok(obj[key]):
            text = expected if isinstance(expected, str) else expected()
            raise self.error(_where(at, key), f"expected {text}, got {got(obj[key])}")
        return obj[key]

    def obj(self, obj, key, at, **kw) -> dict | None:
        return self.value(obj, key, at, lambda v: isinstance(v, dict), "an object", **kw)

    def string(self, obj, key, at, **kw) -> str | None:
        return self.value(obj, key, at, lambda v: isinstance(v, str), "a string", **kw)

    def boolean(self, obj, key, at) -> None:
        self.value(obj, key, at, lambda v: isinstance(v, bool), "true or false")

    def integer(self, obj, key, at, lo=0, hi=None, **kw) -> int | None:
        ok = lambda v: type(v) is int and v >= lo and (hi is None or v <= hi)  # noqa: E731
        expected = f"an integer of at least {lo}" if hi is None else f"an integer from {lo} to {hi}"
        return self.value(obj, key, at, ok, expected, **kw)

    def number(self, obj, key, at, lo=-F32, hi=F32, **kw) -> float | None:
        # NaN fails both comparisons; ints compare exactly, so 10**400 cannot overflow a float here.
        def expected() -> str:
            v = obj[key]
            wide = type(v) is int and lo <= v <= hi  # in range, and still refused: past 64 bits
            return expected_range("a number", lo, hi) + (
                " (an integer of more than 64 bits is not, to numpy: write it with an exponent)"
                if wide
                else ""
            )

        return self.value(obj, key, at, lambda v: is_number(v) and lo <= v <= hi, expected, **kw)

    def numbers(self, obj, key, at, n: int, lo=-F32, hi=F32) -> list | None:
        """A list of ``n`` numbers; a bad one is named by its place (``nodes[0].matrix[5]``)."""
        value = obj.get(key)
        if isinstance(value, list) and len(value) == n and all(is_number(v) and lo <= v <= hi for v in value):
            return value  # the usual case, in one pass
        ok = lambda v: isinstance(v, list) and len(v) == n  # noqa: E731
        value = self.value(obj, key, at, ok, lambda: expected_range(f"{n} numbers", lo, hi))
        for k in range(n if value is not None else 0):
            self.number(value, k, f"{at}.{key}", lo, hi)
        return value

    def choice(self, obj, key, at, choices: tuple, **kw):
        ok = lambda v: type(v) is type(choices[0]) and v in choices  # noqa: E731 (true == 1 in Python)
        return self.value(obj, key, at, ok, "one of " + ", ".join(map(str, choices)), **kw)

    def index(self, obj, key, at, target: str, **kw) -> int | None:
        i = self.value(obj, key, at, lambda v: type(v) is int and v >= 0, "an index", **kw)
        n = len(self.items(target))
        if i is not None and i >= n:
            has = f"it has {n}" if n else "the file has none"
            raise self.error(_where(at, key), f"{i} is not an index of {target} ({has})")
        return i

    def indices(self, obj, key, at, target: str) -> list[int]:
        """A list of distinct indices into ``target``."""
        value = self.value(obj, key, at, lambda v: isinstance(v, list), "a list of indices", default=[])
        seen: set[int] = set()
        for k in range(len(value)):
            i = self.index(value, k, f"{at}.{key}", target)
            if i in seen:
                raise self.error(f"{at}.{key}[{k}]", f"{target}[{i}] is listed twice")
            seen.add(i)
        return value
