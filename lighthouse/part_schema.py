"""What every array-job part file (``compare --shard`` and ``bench --shard``) passes before
``lighthouse merge`` uses a value of it (issue #22): a part comes back from other machines, so it
is outside input, read without trusting it.

Its JSON is read within a size and a nesting depth (a deeply nested document is a RecursionError in
the parser), NaN and Infinity kept as values the schema refuses where they stand; then each value is
checked by a small spec (a function of the value and its place) for its type, range and count, and
unknown or missing keys are errors. Every failure is one SceneError naming the file and the field:
``sheet.part-2-of-3.npz: meta.shard: expected [k, n] with 0 <= k < n, got "ab"``. The parts of one
merge are then checked to be every shard of one job once (``each_part_once``), in time and memory
that follow the parts given, not the count a part claims.
"""

from __future__ import annotations

import itertools
import json
import math
import re
from collections.abc import Callable, Sequence
from pathlib import Path

import numpy as np

from lighthouse.errors import SceneError
from lighthouse.limits import check_regular_file, cut, shown_path

# A part's JSON document (a compare part's meta, a whole bench part): a real one takes about 0.4 KiB
# a cell or a bench row (measured: a 4-cell part's 1.7 KiB, the whole quick suite's 18 rows 9 KiB),
# so this holds some 40 000 cells or every bench configuration 40 times over.
MAX_PART_JSON_BYTES = 16 * 2**20
# Nesting of a part's JSON: the real documents nest 5 deep (bench extras.auto.<scene>.auto_details).
MAX_PART_JSON_DEPTH = 32
# Any string of a part: error messages quote values cut to 80 characters, paths are at most 4096.
MAX_PART_TEXT = 16_384
NAMED_AT_MOST = 10  # parts listed in a message about missing or repeated ones
_LINE_BREAK = re.compile(r"[\x00-\x08\x0a-\x1f\x7f\x85\u2028\u2029]")  # a tab is fine, a new line is not


class NonFinite:
    """NaN or ±Infinity where JSON (but not Python's parser) forbids them: kept as a value so that
    the schema refuses it at its field, rather than the parser at a byte."""

    def __init__(self, name: str) -> None:
        self.name = name


class Where:
    """A place in a part: its file and the key path inside it, for the one line of its error."""

    def __init__(self, file: Path | str, field: str = "") -> None:
        self.file, self.field = str(file), field

    def at(self, key: str | int) -> Where:
        key = key if key != "" else '""'  # an empty key, shown
        step = f"[{key}]" if isinstance(key, int) else (f".{key}" if self.field else key)
        return Where(self.file, self.field + step)

    def error(self, problem: str) -> SceneError:
        # The file as given, uncut: its name is what the line is for (a path is at most 4096 bytes).
        place = f"{self.file}: {cut(self.field, 200)}: " if self.field else f"{self.file}: "
        return SceneError(one_line(place + problem), path=self.file, key=self.field or None)

    def expected(self, what: str, value: object) -> SceneError:
        return self.error(f"expected {what}, got {describe(value)}")


def one_line(message: str) -> str:
    """``message`` with every line break or control character escaped: a key, a value or a file name
    of a part may hold one, and an error is one line."""
    return _LINE_BREAK.sub(lambda m: f"\\u{ord(m.group()):04x}", message)


def describe(value: object) -> str:
    """A value as an error quotes it: scalars as JSON writes them (cut), containers by their size."""
    if isinstance(value, NonFinite):
        return value.name
    if isinstance(value, dict):
        return f"an object of {len(value)} key{'s' if len(value) != 1 else ''}"
    if isinstance(value, list):  # a short list of plain values as it is: [0, 1e+12]
        plain = all(isinstance(v, (str, int, float, type(None))) and len(str(v)) < 20 for v in value)
        return cut(json.dumps(value)) if 0 < len(value) <= 4 and plain else f"a list of {len(value)}"
    if isinstance(value, float) and not math.isfinite(value):
        return str(value)
    if isinstance(value, int) and not isinstance(value, bool) and value.bit_length() > 64:
        return f"an integer of {len(str(value))} digits"
    return cut(json.dumps(value, ensure_ascii=False))


def check_part_file(path: Path, what: str, limit: int) -> int:
    """limits.check_regular_file (a FIFO, a device or a folder refused before opening, the size
    bounded), its error in a part's own form (``file: field: ...``, the file named whole)."""
    try:
        return check_regular_file(path, what, limit)
    except SceneError as exc:
        raise Where(path).error(str(exc).removeprefix(f"{shown_path(path)}: ")) from None


# -- the JSON, read within bounds


def _string_quotes(code: np.ndarray) -> np.ndarray:
    """The places of the quotes that open or close strings: those after an even run of backslashes."""
    quotes = np.flatnonzero(code == ord('"'))
    slash = code == ord("\\")
    if quotes.size == 0 or not slash.any():
        return quotes
    place = np.arange(code.size, dtype=np.int32)
    last_other = np.maximum.accumulate(np.where(slash, np.int32(-1), place))  # at or before each byte
    before = np.maximum(quotes - 1, 0)
    run = np.where(quotes > 0, before - last_other[before], 0)
    return quotes[run % 2 == 0]


def _depth(data: bytes) -> int:
    """How deep the brackets outside strings nest: found before parsing, since the parser recurses.
    Vectorised, a few bytes of memory a byte (regular expressions over strings cost hundreds)."""
    code = np.frombuffer(data, np.uint8)
    if code.size == 0:
        return 0
    toggle = np.zeros(code.size, np.int8)
    toggle[_string_quotes(code)] = 1
    outside = np.cumsum(toggle, dtype=np.int32) % 2 == 0  # a quote that opens a string counts inside
    del toggle
    step = ((code == ord("[")) | (code == ord("{"))).view(np.int8) - ((code == ord("]")) | (code == ord("}")))
    step[~outside] = 0
    return int(np.cumsum(step, dtype=np.int32).max())


def _pairs(where: Where):
    def hook(pairs: list) -> dict:
        out = dict(pairs)
        if len(out) != len(pairs):  # the parser would keep the last: which one did the writer mean?
            seen: set[str] = set()
            twice = next(k for k, _ in pairs if k in seen or seen.add(k))
            raise where.error(f"the key {describe(twice)} is given twice in one object")
        return out

    return hook


def read_json(data: bytes, where: Where) -> object:
    """A part's JSON document from ``data``, within MAX_PART_JSON_BYTES and MAX_PART_JSON_DEPTH."""
    if len(data) > MAX_PART_JSON_BYTES:
        raise where.error(
            f"{len(data)} bytes of JSON, over the limit of {MAX_PART_JSON_BYTES} "
            f"({MAX_PART_JSON_BYTES >> 20} MiB)"
        )
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError as exc:
        raise where.error(f"not UTF-8 text (byte {exc.start})") from None
    if _depth(data) > MAX_PART_JSON_DEPTH:
        raise where.error(f"JSON nested deeper than {MAX_PART_JSON_DEPTH} levels")
    try:
        return json.loads(text, parse_constant=NonFinite, object_pairs_hook=_pairs(where))
    except ValueError as exc:  # JSONDecodeError, and an integer of more than 4300 digits
        raise where.error(f"not JSON: {cut(str(exc))}") from None


# -- specs: each checks one value at its place and returns it (or what it stands for)

Spec = Callable[[object, Where], object]


def text(value: object, where: Where, limit: int = MAX_PART_TEXT) -> str:
    if not isinstance(value, str):
        raise where.expected("a string", value)
    if len(value) > limit:
        raise where.error(f"a string of {len(value)} characters, over the limit of {limit}")
    bad = _LINE_BREAK.search(value)
    if bad:
        raise where.error(f"a string with a control character ({bad.group()!r}), which a part never writes")
    return value


def boolean(value: object, where: Where) -> bool:
    if not isinstance(value, bool):
        raise where.expected("true or false", value)
    return value


def integer(low: int = 0, high: int | None = None) -> Spec:
    """A whole number in [low, high] (JSON's 1.0 is not one: the writer writes ints as ints)."""
    span = f"from {low} to {high}" if high is not None else f"at least {low}"

    def check(value: object, where: Where) -> int:
        if not isinstance(value, int) or isinstance(value, bool):
            raise where.expected(f"a whole number {span}", value)
        if value < low or (high is not None and value > high):
            raise where.expected(f"a whole number {span}", value)
        return value

    return check


def number(low: float = 0.0) -> Spec:
    """A finite number of at least ``low`` (times, errors and counts are never negative)."""

    def check(value: object, where: Where) -> float:
        ok = isinstance(value, (int, float)) and not isinstance(value, bool)
        if not ok or not math.isfinite(value) or value < low:
            raise where.expected(f"a finite number of at least {low:g}", value)
        return value

    return check


def nullable(spec: Spec) -> Spec:
    return lambda value, where: None if value is None else spec(value, where)


def const(expected: object) -> Spec:
    def check(value: object, where: Where) -> object:
        if value != expected or type(value) is not type(expected):
            raise where.expected(describe(expected), value)
        return value

    return check


def list_of(spec: Spec, length: int | None = None, least: int = 0) -> Spec:
    def check(value: object, where: Where) -> list:
        if not isinstance(value, list):
            raise where.expected("a list", value)
        if length is not None and len(value) != length:
            raise where.expected(f"a list of {length}", value)
        if len(value) < least:
            raise where.expected(f"a list of at least {least}", value)
        return [spec(v, where.at(i)) for i, v in enumerate(value)]

    return check


def dict_of(spec: Spec) -> Spec:
    """An object of any string keys, each value checked by ``spec``."""

    def check(value: object, where: Where) -> dict:
        if not isinstance(value, dict):
            raise where.expected("an object", value)
        return {text(k, where): spec(v, where.at(k)) for k, v in value.items()}

    return check


def record(required: dict[str, Spec], optional: dict[str, Spec] | None = None) -> Spec:
    """An object of exactly these keys (the optional ones may be absent); any other is an error."""
    optional = optional or {}

    def check(value: object, where: Where) -> dict:
        if not isinstance(value, dict):
            raise where.expected("an object", value)
        for key in value:
            if key not in required and key not in optional:
                known = ", ".join([*required, *optional])
                raise where.at(key).error(f"not a key of this part ({cut(known, 200)})")
        missing = next((k for k in required if k not in value), None)
        if missing is not None:
            raise where.at(missing).error("missing")
        specs = {**required, **optional}
        return {k: specs[k](v, where.at(k)) for k, v in value.items()}

    return check


def shard(value: object, where: Where) -> tuple[int, int]:
    """[k, n]: part k (0-based) of n, as --shard K/N and the part's file name say."""
    ok = (
        isinstance(value, list)
        and len(value) == 2
        and all(isinstance(v, int) and not isinstance(v, bool) for v in value)
        and 0 <= value[0] < value[1]
    )
    if not ok:
        raise where.expected("[k, n] with 0 <= k < n", value)
    return value[0], value[1]


# -- the parts of one merge, together


def same(parts: Sequence[tuple[Where, dict]], keys: Sequence[str], what: str) -> None:
    """Every part agrees with the first on ``keys`` (of one comparison, of one bench)."""
    (first_at, first), *rest = parts
    for where, doc in rest:
        for key in keys:
            if doc[key] != first[key]:
                raise where.at(key).error(f"another {what} than {first_at.file} ({key} differs)")


def _listed(numbers) -> str:
    shown = list(itertools.islice(numbers, NAMED_AT_MOST + 1))
    more = ", ..." if len(shown) > NAMED_AT_MOST else ""
    return ", ".join(map(str, shown[:NAMED_AT_MOST])) + more


def each_part_once(parts: Sequence[tuple[Where, tuple[int, int]]]) -> int:
    """N, where the parts given are each of k = 0..N-1 of one N once; else an error naming what is
    missing or repeated. Never counts to a claimed N: at most the parts given plus a few."""
    counts = [n for _, (_, n) in parts]
    count = len(parts) if len(parts) in counts else counts[0]  # the count the parts given agree with
    right = parts[counts.index(count)][0]
    for where, (_, n) in parts:
        if n != count:
            raise where.at("shard").error(f"a part of {n}, but {right.file} is a part of {count}")
    seen: dict[int, Where] = {}
    twice = []
    for where, (k, _) in parts:
        if k in seen:
            twice.append(k)
        seen.setdefault(k, where)
    missing = (k for k in range(count) if k not in seen)  # stops after a few: len(seen) + 11 steps
    if len(seen) == count and not twice:
        return count
    lacking = count - len(seen)
    raise SceneError(
        f"merge: the parts of {count} are not each there once"
        + (f"; missing {_listed(missing)}" if lacking else "")
        + (f" ({lacking} parts)" if lacking > NAMED_AT_MOST else "")
        + (f"; given twice {_listed(sorted(set(twice)))}" if twice else "")
    )
