"""``check --spaces`` as a library call: a scene rendered with its lighting in each space, and how
far each pair disagrees in 8-bit steps (rigid transforms and uniform scale must agree within one).
Screen space is compared with eye space, both single-sample where the scene multisamples (screen
space shades one sample a pixel); a scene screen space cannot light (per-vertex shading) says why."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from lighthouse.scene.model import SPACES

PAIRS = (("object", "world"), ("eye", "world"), ("object", "eye"), ("screen", "eye"))


def space_overrides(count: int, space: str) -> list[str]:
    """Force one lighting space on the scene and on every object (an object's own space would win)."""
    return [f"shading.space={space}", *(f"objects[{i}].shading.space={space}" for i in range(count))]


@dataclass(frozen=True)
class PairDifference:
    a: str
    b: str
    largest: int  # 8-bit steps
    beyond_one: float  # share of pixels more than one step apart
    note: str = ""  # how the pair was compared, or why it could not be


@dataclass(frozen=True)
class SpaceReport:
    pairs: tuple[PairDifference, ...]
    skewed: tuple[str, ...]  # objects under non-uniform scale (object space is wrong there)

    @property
    def worst(self) -> int:
        return max(p.largest for p in self.pairs)

    @property
    def spaces(self) -> int:
        return len({s for p in self.pairs if p.largest >= 0 for s in (p.a, p.b)})


def compare_spaces(session, scene: Path, sets=()) -> SpaceReport:
    from lighthouse import maths
    from lighthouse.errors import SceneError
    from lighthouse.output.encode import to_8bit
    from lighthouse.scene import load_scene

    file = load_scene(scene, sets)
    count = len(file.scene.objects)
    forward = [s for s in SPACES if s != "screen"]
    loaded = {s: session.load(scene, [*sets, *space_overrides(count, s)]) for s in forward}
    codes = {s: to_8bit(session.render(loaded[s])).astype(int) for s in forward}
    notes: dict[str, str] = {}
    single = ["render.samples=1"] if file.scene.render.samples > 1 else []
    try:
        screen = session.load(scene, [*sets, *space_overrides(count, "screen"), *single])
        codes["screen"] = to_8bit(session.render(screen)).astype(int)
        if single:
            eye = session.load(scene, [*sets, *space_overrides(count, "eye"), *single])
            codes["eye/1"] = to_8bit(session.render(eye)).astype(int)
            notes["screen"] = "both single-sample: screen space shades one sample a pixel"
    except SceneError as exc:
        notes["screen"] = f"not compared: {str(exc).split(': ', 1)[-1]}"
    pairs = []
    for a, b in PAIRS:
        if a not in codes:
            pairs.append(PairDifference(a, b, -1, 0.0, notes.get(a, "")))
            continue
        other = codes["eye/1"] if a == "screen" and "eye/1" in codes else codes[b]
        d = np.abs(codes[a] - other)
        pairs.append(PairDifference(a, b, int(d.max()), float((d.max(axis=-1) > 1).mean()), notes.get(a, "")))
    skewed = tuple(n.name for n in loaded["object"].nodes if not maths.is_uniform_scale(n.matrix))
    return SpaceReport(tuple(pairs), skewed)
