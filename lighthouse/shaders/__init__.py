"""GLSL programs specialised to a scene: features, assembly with includes, driver-log mapping."""

from pathlib import Path

from lighthouse.shaders.assemble import Assembled, assemble, builtin_glsl_dir
from lighthouse.shaders.features import Features, program_features
from lighthouse.shaders.program_set import (
    FORWARD_STAGES,
    GEOMETRY_STAGES,
    LIGHTING_STAGES,
    SHADOW_STAGES,
    Program,
    program_set,
)


def scene_programs(scene) -> list[Program]:
    """Every distinct program ``scene`` compiles for its objects, in order: (the pass, its stage
    files, its defines, the objects drawn with it, a custom model's file or None); ``render
    --explain`` and ``lighthouse shaders`` list these (an object in screen space has two, the
    geometry and the lighting pass's). Its program set's (shaders/program_set.py)."""
    return list(program_set(scene).programs)


def search_path(user_dir=None) -> tuple:
    """The GLSL roots in lookup order: a user folder (if any) over the built-in glsl/. They are the
    include sandbox: nothing outside them is read (see assemble)."""
    return ((Path(user_dir).resolve(),) if user_dir else ()) + (builtin_glsl_dir(),)


__all__ = [
    "FORWARD_STAGES",
    "GEOMETRY_STAGES",
    "LIGHTING_STAGES",
    "SHADOW_STAGES",
    "Assembled",
    "Features",
    "assemble",
    "builtin_glsl_dir",
    "program_features",
    "program_set",
    "scene_programs",
    "search_path",
]
