"""The shadow scenes and measures (lighthouse/benchmark/shadows.py), for the tests."""

from lighthouse.benchmark.shadows import detachment, measure, scene_text, shadow_setting

__all__ = ["detachment", "measure", "scene_text", "shadow_setting"]
