"""A scene's program set: each object's features and every distinct program the scene compiles,
built once a scene in this one place and read by the passes, ``render --explain`` and
``lighthouse shaders`` (a scene is frozen, so its set is too)."""

from __future__ import annotations

import weakref
from dataclasses import dataclass
from pathlib import Path

from lighthouse.scene.lights import TABLE as LIGHTS
from lighthouse.shaders.assemble import defines_key
from lighthouse.shaders.features import Features, program_features, shadow_defines

FORWARD_STAGES = ("forward.vert", "forward.frag")
# Screen space: the geometry pass (the surface alone) and the lighting pass (the model and lights).
GEOMETRY_STAGES = ("forward.vert", "deferred/geometry.frag")
LIGHTING_STAGES = ("fullscreen.vert", "deferred/lighting.frag")
# The shadow pass (frame/shadows.py): every object's depth into each view of a light's map.
SHADOW_STAGES = ("shadow/depth.vert", "shadow/depth.frag")

# (the pass, its stage files, its defines, the objects drawn with it, a custom model's file or None)
Program = tuple[str, tuple[str, str], dict, list[str], Path | None]


@dataclass(frozen=True, eq=False)
class ProgramSet:
    features: dict  # node -> its Features
    programs: tuple[Program, ...]

    def of(self, node) -> Features:
        return self.features[node]


def _programs(scene, features: dict) -> tuple[Program, ...]:
    programs: dict[tuple, tuple] = {}
    # The shadow pass's depth programs: every object into every view (radial: a cone's or a cube's).
    kinds = {LIGHTS[li.type].shadow.radial for li in scene.lights if li.shadow is not None}
    for radial in sorted(kinds):
        names = [node.name for node in scene.nodes]
        programs[("shadow", radial)] = ("shadow", SHADOW_STAGES, shadow_defines(radial), names, None)
    for node in scene.nodes:
        f = features[node]
        if node.shading.space == "screen":
            uses = [
                ("gbuffer", GEOMETRY_STAGES, f.geometry_defines(), None),
                ("lighting", LIGHTING_STAGES, f.lighting_defines(), f.model_path),
            ]
        else:
            uses = [("forward", FORWARD_STAGES, f.defines(), f.model_path)]
        for name, stages, defines, model in uses:
            key = (stages, defines_key(defines), model)
            programs.setdefault(key, (name, stages, defines, [], model))[3].append(node.name)
    return tuple(programs.values())


_sets: weakref.WeakKeyDictionary = weakref.WeakKeyDictionary()


def program_set(scene) -> ProgramSet:
    """``scene``'s program set, built on first asking."""
    found = _sets.get(scene)
    if found is None:
        features = {node: program_features(scene, node) for node in scene.nodes}
        found = _sets[scene] = ProgramSet(features, _programs(scene, features))
    return found
