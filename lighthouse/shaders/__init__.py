"""GLSL programs specialised to a scene: features, assembly with includes, driver-log mapping."""

from lighthouse.shaders.assemble import Assembled, assemble, builtin_glsl_dir
from lighthouse.shaders.features import Features, program_features

FORWARD_STAGES = ("forward.vert", "forward.frag")

__all__ = ["FORWARD_STAGES", "Assembled", "Features", "assemble", "builtin_glsl_dir", "program_features"]
