"""``check --spaces`` as a library call: a scene rendered with its lighting in each space, and how
far each pair disagrees in 8-bit steps (rigid transforms and uniform scale must agree within one)."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from lighthouse.scene.model import SPACES

PAIRS = (("object", "world"), ("eye", "world"), ("object", "eye"))


def space_overrides(count: int, space: str) -> list[str]:
    """Force one lighting space on the scene and on every object (an object's own space would win)."""
    return [f"shading.space={space}", *(f"objects[{i}].shading.space={space}" for i in range(count))]


@dataclass(frozen=True)
class PairDifference:
    a: str
    b: str
    largest: int  # 8-bit steps
    beyond_one: float  # share of pixels more than one step apart


@dataclass(frozen=True)
class SpaceReport:
    pairs: tuple[PairDifference, ...]
    skewed: tuple[str, ...]  # objects under non-uniform scale (object space is wrong there)

    @property
    def worst(self) -> int:
        return max(p.largest for p in self.pairs)


def compare_spaces(session, scene: Path, sets=()) -> SpaceReport:
    from lighthouse import maths
    from lighthouse.output.encode import to_8bit
    from lighthouse.scene import load_scene

    count = len(load_scene(scene, sets).scene.objects)
    loaded = {s: session.load(scene, [*sets, *space_overrides(count, s)]) for s in SPACES}
    codes = {s: to_8bit(session.render(loaded[s])).astype(int) for s in SPACES}
    pairs = []
    for a, b in PAIRS:
        d = np.abs(codes[a] - codes[b])
        pairs.append(PairDifference(a, b, int(d.max()), float((d.max(axis=-1) > 1).mean())))
    skewed = tuple(n.name for n in loaded["object"].nodes if not maths.is_uniform_scale(n.matrix))
    return SpaceReport(tuple(pairs), skewed)
