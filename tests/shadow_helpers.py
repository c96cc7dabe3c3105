"""The shadow scenes and measures (bench/scenes/shadows.py), for the tests."""

from bench.scenes.shadows import detachment, measure, scene_text, shadow_setting

__all__ = ["detachment", "measure", "scene_text", "shadow_setting"]
