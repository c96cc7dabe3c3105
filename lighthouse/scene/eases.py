"""The ease functions of ``animate:`` entries, one table: each maps the fraction u in [0, 1] of the
way between two keys to the weight of the second key. The model's ``ease`` choices, the docs and
the interpolation read it; nothing else lists the names."""

from __future__ import annotations

import itertools
from collections.abc import Callable
from dataclasses import dataclass


@dataclass(frozen=True)
class Ease:
    name: str
    weight: Callable[[float], float]
    doc: str
    numeric: bool = True  # interpolates numbers (and lists of numbers); step holds any value


def _smoothstep(u: float) -> float:
    return u * u * (3.0 - 2.0 * u)


TABLE: dict[str, Ease] = {
    e.name: e
    for e in (
        Ease("linear", lambda u: u, "straight lines between keys"),
        Ease("smooth", _smoothstep, "smoothstep 3u^2 - 2u^3 between keys (no speed at each key)"),
        Ease("step", lambda u: 0.0, "each key's value held until the next key", numeric=False),
    )
}
NAMES = tuple(TABLE)


def mix(a, b, w: float):
    """``a`` to ``b`` by weight ``w``, component-wise for lists; ``a`` itself at w = 0 and ``b`` at
    w = 1 (so a key's value is exactly the value written, integers staying integers)."""
    if w == 0.0:
        return a
    if w == 1.0:
        return b
    if isinstance(a, list):
        return [x + (y - x) * w for x, y in zip(a, b, strict=True)]
    return a + (b - a) * w


def value_at(keys: list[tuple[float, object]], ease: str, t: float):
    """The value of keys ``[(t, value), ...]`` (ascending t) at time ``t``: held before the first
    key and after the last, eased between neighbours."""
    if t <= keys[0][0]:
        return keys[0][1]
    if t >= keys[-1][0]:
        return keys[-1][1]
    # The first pair ending after t: at a key's own time the pair it starts (its value exactly), and
    # of keys sharing a time (a jump) the last one's.
    (t0, a), (t1, b) = next(pair for pair in itertools.pairwise(keys) if t < pair[1][0])
    return mix(a, b, TABLE[ease].weight((t - t0) / (t1 - t0)))
