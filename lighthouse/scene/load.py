"""A scene file (plus --set overrides) to a validated, frozen Scene, in stages: YAML with marks,
overrides, per-object shading merged over the scene's, typed conversion, cross-key checks."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any

from lighthouse.scene.convert import convert
from lighthouse.scene.model import Scene, Shading
from lighthouse.scene.overrides import apply_overrides
from lighthouse.scene.source import Source, parse_yaml, read_yaml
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


def _merge_shading(data: dict, src: Source) -> None:
    """Give each object the scene's shading keys under its own overrides (after checking the scene's)."""
    scene_shading = data.get("shading", {})
    convert(scene_shading, Shading, src, ("shading",))
    for obj in data.get("objects") or ():
        if isinstance(obj, dict) and isinstance(scene_shading, dict):
            own = obj.get("shading", {})
            if isinstance(own, dict):
                obj["shading"] = {**scene_shading, **own}
            # otherwise the typed conversion reports objects[i].shading's type


def build_scene(data: Any, src: Source, path: Path, overrides=()) -> SceneFile:
    data = apply_overrides(data, overrides, src)
    if not isinstance(data, dict):
        raise src.error((), "expected a mapping of scene keys (camera, lights, objects, shading, render)")
    _merge_shading(data, src)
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
