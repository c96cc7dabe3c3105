"""Scene files: parsed with locations, validated into a frozen model, resolved into world space."""

from lighthouse.scene.load import SceneFile, load_scene, scene_from_text
from lighthouse.scene.resolve import ResolvedScene, resolve

__all__ = ["ResolvedScene", "SceneFile", "load_scene", "resolve", "scene_from_text"]
