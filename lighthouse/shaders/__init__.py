"""GLSL programs specialised to a scene: features, assembly with includes, driver-log mapping."""

from lighthouse.shaders.assemble import Assembled, assemble, builtin_glsl_dir
from lighthouse.shaders.features import Features, program_features

FORWARD_STAGES = ("forward.vert", "forward.frag")


def search_path(user_dir=None) -> tuple:
    """The GLSL roots in lookup order: a user folder (if any) over the built-in glsl/."""
    from pathlib import Path

    return ((Path(user_dir).resolve(),) if user_dir else ()) + (builtin_glsl_dir(),)


__all__ = [
    "FORWARD_STAGES",
    "Assembled",
    "Features",
    "assemble",
    "builtin_glsl_dir",
    "program_features",
    "search_path",
]
