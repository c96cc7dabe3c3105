"""``--vary key.path=v1,v2,...``: the settings of a comparison sheet's cells.

Values are one YAML flow list without its brackets (``lambert,phong``, ``[256, 256],[512, 512]``).
Every combination is validated before anything renders, with errors located at the option; a key
that one cell's settings cannot use (cel_specular in a gooch cell, sigma in a hull outline's cell) is
left out of that cell.
"""

from __future__ import annotations

import copy
import itertools
from dataclasses import dataclass
from pathlib import Path

import yaml

from lighthouse.errors import SceneError
from lighthouse.limits import cut
from lighthouse.scene import shading_models
from lighthouse.scene.load import SceneFile, build_scene
from lighthouse.scene.model import OUTLINE_TYPES, POST_OUTLINES, Shading, outline_keys
from lighthouse.scene.overrides import apply_overrides, parse_key_path, split_assignment
from lighthouse.scene.source import Source, format_path, parse_yaml, read_yaml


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
        # Read as scene files are, under the same bounds (limits.py): depth, values, aliases.
        values, _ = parse_yaml(f"[{raw}]", "")
    except SceneError as exc:
        why = str(exc).split("invalid YAML: ", 1)[-1]
        raise SceneError(f"--vary {key}: cannot read the values {cut(repr(raw))}: {why}") from None
    if not values:
        raise SceneError(f"--vary {key}: give at least one value, e.g. --vary {key}=a,b")
    if len(set(map(_text, values))) != len(values):
        raise SceneError(f"--vary {key}: a value is repeated")
    return Vary(key, tuple(values), tuple(_text(v) for v in values))


def cell_overrides(varies: list[Vary]) -> list[tuple[int, ...]]:
    """Index tuples of every combination, the first key slowest."""
    return list(itertools.product(*(range(len(v.values)) for v in varies)))


@dataclass(frozen=True)
class LeftOut:
    """A setting one cell of a comparison cannot use, left out of that cell (the sheet says so)."""

    key: str  # as the cells' labels name keys: its last part
    by: str  # the model that does not read it, or the outline method that cannot use it
    path: str = ""  # where it was: shading.cel_specular, objects[1].shading.ramp

    @property
    def reason(self) -> str:
        return _reason(self.key, [self.by])


def _reason(key: str, by: list[str]) -> str:
    if key == "samples":
        return f"{shading_models.and_list(by)} outlines work on single-sample buffers"
    if all(b in OUTLINE_TYPES for b in by):  # no shading model is named as an outline method
        return f"not used by {shading_models.and_list(by)} outlines"
    return f"not used by {shading_models.and_list(by)}"


def footnotes(cells: list[tuple[LeftOut, ...]]) -> list[str]:
    """One line per reason, its keys together: 'ramp and cel_specular: not used by gooch (left out
    of 1 cell)'."""
    by: dict[str, dict[str, None]] = {}
    count: dict[str, int] = {}
    for left in cells:
        for item in left:
            by.setdefault(item.key, {})[item.by] = None
        for key in dict.fromkeys(item.key for item in left):
            count[key] = count.get(key, 0) + 1
    lines: dict[str, list[str]] = {}
    for key, names in by.items():
        n = count[key]
        tail = f"{_reason(key, list(names))} (left out of {n} cell{'s' if n != 1 else ''})"
        lines.setdefault(tail, []).append(key)
    return [f"{shading_models.and_list(keys)}: {tail}" for tail, keys in lines.items()]


def load_cell(path: Path, assignments) -> tuple[SceneFile, tuple[LeftOut, ...]]:
    """One cell's scene: the file with its assignments, less what the cell's settings cannot use.

    A plain render refuses such a key (it would be silently dropped); across a comparison the
    same key is meant for the cells that read it, so each other cell leaves it out instead.
    """
    data, src = read_yaml(path)
    assignments, at = frame_time(assignments)
    data = apply_overrides(data, assignments, src)
    left = _leave_out(data, src) if isinstance(data, dict) else ()
    return build_scene(data, src, path, time=at, asked="--vary time"), left


def frame_time(assignments) -> tuple[list, float]:
    """``time=<seconds>`` (``--vary time=0,0.5,1``) picks the frame of the animation a cell shows
    (the key ``time`` itself takes a mapping, so a number cannot mean it); the other assignments."""
    rest, at = [], 0.0
    for item in assignments:
        text = item[1] if isinstance(item, tuple) else item
        key, _, raw = text.partition("=")
        if key.strip() == "time":
            value = parse_yaml(raw, "time")[0]  # under the scene's bounds (limits.py)
            if isinstance(value, (int, float)) and not isinstance(value, bool):
                at = float(value)
                continue
        rest.append(item)
    return rest, at


def leave_out(data: dict, src: Source) -> tuple[LeftOut, ...]:
    """What ``data``'s settings cannot use, taken out of it (and of ``src``'s locations)."""
    return _leave_out(data, src)


def inapplicable(data) -> tuple[LeftOut, ...]:
    """What ``data``'s settings cannot use, leaving ``data`` as it is."""
    if not isinstance(data, dict):
        return ()
    return _leave_out(copy.deepcopy(data), Source("", {}, {}))


def _drop(holder: dict, key: str, src: Source, path: tuple) -> None:
    del holder[key]
    for table in (src.values, src.keys):
        for p in [p for p in table if p[: len(path)] == path]:
            del table[p]


def _model(shading, default: str | None) -> str | None:
    name = shading.get("model", default) if isinstance(shading, dict) else default
    return name if name in shading_models.TABLE else None  # an unknown one is the conversion's to report


def _leave_out(data: dict, src: Source) -> tuple[LeftOut, ...]:
    left: list[LeftOut] = []
    scene_shading = data.get("shading")
    scene_model = _model(scene_shading, Shading().model)
    objects = data.get("objects")
    own = [  # (index, its own shading, its model)
        (i, o.get("shading"), _model(o.get("shading"), scene_model))
        for i, o in enumerate(objects if isinstance(objects, list) else ())
        if isinstance(o, dict)
    ]
    for key in shading_models.owned_shading_keys():
        full = f"shading.{key}"
        if (
            isinstance(scene_shading, dict)
            and scene_shading.get(key) is not None
            and scene_model
            and shading_models.refusal(full, scene_model)
        ):
            # An object of a model that reads it keeps what it would have inherited.
            for _, sh, m in own:
                if isinstance(sh, dict) and key not in sh and m and full in shading_models.TABLE[m].reads:
                    sh[key] = copy.deepcopy(scene_shading[key])
            _drop(scene_shading, key, src, ("shading", key))
            left.append(LeftOut(key, scene_model, f"shading.{key}"))
        for i, sh, m in own:
            if isinstance(sh, dict) and sh.get(key) is not None and m and shading_models.refusal(full, m):
                _drop(sh, key, src, ("objects", i, "shading", key))
                left.append(LeftOut(key, m, format_path(("objects", i, "shading", key))))
    left += _leave_out_outline_keys(data, src, own)
    left += _leave_out_uniforms(data, src, own, scene_model)
    outline, render = data.get("outline"), data.get("render")
    method = outline.get("method", "hull") if isinstance(outline, dict) else None
    samples = render.get("samples") if isinstance(render, dict) else None
    if method in POST_OUTLINES and isinstance(samples, int) and samples > 1:
        _drop(render, "samples", src, ("render", "samples"))
        left.append(LeftOut("samples", method, "render.samples"))
    return tuple(dict.fromkeys(left))


def _leave_out_uniforms(data: dict, src: Source, own: list, scene_model: str | None) -> list[LeftOut]:
    """uniforms: in a cell with no user GLSL to read them (--vary shading.model=blinn-phong,custom:
    the blinn-phong cell), or on an object whose model is not custom there: left out. Where a
    shaders: folder may declare them, they stay, checked as a render checks them."""
    if data.get("shaders") is not None:
        return []
    custom = [i for i, _, m in own if m == "custom"]
    left = []
    if isinstance(data.get("uniforms"), dict) and not custom:
        _drop(data, "uniforms", src, ("uniforms",))
        left.append(LeftOut("uniforms", scene_model or "", "uniforms"))
    for i, _, m in own:
        obj = data["objects"][i]
        if isinstance(obj.get("uniforms"), dict) and m != "custom" and m is not None:
            _drop(obj, "uniforms", src, ("objects", i, "uniforms"))
            left.append(LeftOut("uniforms", m, format_path(("objects", i, "uniforms"))))
    return left


def _leave_out_outline_keys(data: dict, src: Source, own: list) -> list[LeftOut]:
    """Keys an outline's method has not (sigma in a hull cell of --vary outline.method=...)."""
    left = []
    places = [(("outline",), data.get("outline"))]
    places += [(("objects", i, "outline"), data["objects"][i].get("outline")) for i, _, _ in own]
    for path, outline in places:
        if not isinstance(outline, dict):
            continue
        method = outline.get("method", OUTLINE_TYPES["hull"].tag_default)
        if not isinstance(method, str) or method not in OUTLINE_TYPES:
            continue  # the conversion reports it
        keys = outline_keys(method)
        # Only another method's keys: one no method has (a misspelling) stays the conversion's error.
        others = {k for m in OUTLINE_TYPES for k in outline_keys(m)} - set(keys)
        for key in [k for k in outline if k in others]:
            _drop(outline, key, src, path + (key,))
            left.append(LeftOut(key, method, format_path(path + (key,))))
    return left
