"""``--vary key.path=v1,v2,...``: the settings of a comparison sheet's cells.

Values are one YAML flow list without its brackets (``lambert,phong``, ``[256, 256],[512, 512]``).
Every combination is validated before anything renders, with errors located at the option.
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass

import yaml

from lighthouse.errors import SceneError
from lighthouse.scene.overrides import parse_key_path, split_assignment


@dataclass(frozen=True)
class Vary:
    key: str
    values: tuple  # parsed values
    texts: tuple[str, ...]  # each value as the user should read it

    def assignment(self, i: int) -> str:
        return f"{self.key}={self.texts[i]}"


def _text(value) -> str:
    return yaml.safe_dump(value, default_flow_style=True).strip().removesuffix("...").strip()


def parse_vary(option: str) -> Vary:
    key, raw = split_assignment(option)
    parse_key_path(key)
    try:
        values = yaml.safe_load(f"[{raw}]")
    except yaml.YAMLError as exc:
        raise SceneError(
            f"--vary {key}: cannot read the values {raw!r}: {getattr(exc, 'problem', exc)}"
        ) from None
    if not values:
        raise SceneError(f"--vary {key}: give at least one value, e.g. --vary {key}=a,b")
    if len(set(map(_text, values))) != len(values):
        raise SceneError(f"--vary {key}: a value is repeated")
    return Vary(key, tuple(values), tuple(_text(v) for v in values))


def cell_overrides(varies: list[Vary]) -> list[tuple[int, ...]]:
    """Index tuples of every combination, the first key slowest."""
    return list(itertools.product(*(range(len(v.values)) for v in varies)))
