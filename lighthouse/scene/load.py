"""A scene file (plus --set overrides) to a validated, frozen Scene, in stages: YAML with marks,
overrides, per-object shading merged over the scene's, typed conversion, cross-key checks."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any

from lighthouse.scene.convert import convert
from lighthouse.scene.model import OUTLINE_TYPES, POST_OUTLINES, Outline, Scene, Shading, outline_keys
from lighthouse.scene.overrides import apply_overrides
from lighthouse.scene.source import Source, parse_yaml, read_yaml
from lighthouse.scene.uniform_values import check_uniform_data
from lighthouse.scene.validate import check_scene


@dataclass(frozen=True)
class SceneFile:
    """A validated scene and where it came from (for locating later errors and relative paths)."""

    scene: Scene
    source: Source
    path: Path

    @property
    def name(self) -> str:
        return self.scene.name or self.path.stem

    @property
    def base(self) -> Path:
        return self.path.parent


def _inherit(data: dict, src: Source, key: str, struct: type, inherits=lambda raw: True, merge=None) -> None:
    """Give each object the scene's ``key`` under its own overrides (after checking the scene's)."""
    scene_value = data.get(key)
    if scene_value is None:
        return
    convert(scene_value, struct, src, (key,))
    if not isinstance(scene_value, dict) or not inherits(scene_value):
        return
    objects = data.get("objects")
    for obj in objects if isinstance(objects, list) else ():  # a wrong type is the conversion's to report
        if not isinstance(obj, dict):
            continue  # the typed conversion reports it
        if key not in obj:
            obj[key] = dict(scene_value)
        elif isinstance(obj[key], dict):
            obj[key] = merge(scene_value, obj[key]) if merge else {**scene_value, **obj[key]}
        # otherwise (null, or a wrong type) the object's own value stands


def _outline_method(raw: dict) -> None:
    """A tagged union needs its tag: an outline without ``method`` is a hull (before conversion)."""
    raw.setdefault("method", OUTLINE_TYPES["hull"].tag_default)


def _merge_outline(scene_value: dict, own: dict) -> dict:
    """An object's outline over the scene's: of another method, only the keys that method has (the
    scene's others were written for the scene's method, and are no error of the object's)."""
    method = own["method"]
    # An unknown method (or a wrong type) is the conversion's to report.
    if isinstance(method, str) and method != scene_value["method"] and method in OUTLINE_TYPES:
        keys = outline_keys(method)
        scene_value = {k: v for k, v in scene_value.items() if k in keys}
    return {**scene_value, **own}


def _default_methods(data: dict) -> None:
    objects = data.get("objects")
    for holder in [data, *(objects if isinstance(objects, list) else ())]:
        if isinstance(holder, dict) and isinstance(holder.get("outline"), dict):
            _outline_method(holder["outline"])


def build_scene(data: Any, src: Source, path: Path, overrides=()) -> SceneFile:
    data = apply_overrides(data, overrides, src)
    if not isinstance(data, dict):
        raise src.error((), "expected a mapping of scene keys (camera, lights, objects, shading, render)")
    check_uniform_data(data, src)
    _inherit(data, src, "shading", Shading)
    # Post-process outlines belong to the frame; hull and wireframe are drawn per object.
    _default_methods(data)
    _inherit(data, src, "outline", Outline, lambda raw: raw["method"] not in POST_OUTLINES, _merge_outline)
    scene = convert(data, Scene, src)
    check_scene(scene, src)
    return SceneFile(scene, src, path)


def load_scene(path: str | Path, overrides=()) -> SceneFile:
    path = Path(path)
    data, src = read_yaml(path)
    return build_scene(data, src, path, overrides)


def scene_from_text(text: str, name: str = "<scene>", overrides=()) -> SceneFile:
    """For tests and tools: a scene from YAML text, relative paths against the current directory."""
    data, src = parse_yaml(text, name)
    return build_scene(data, src, Path(name), overrides)
