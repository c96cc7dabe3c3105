"""GLSL programs specialised to a scene: features, assembly with includes, driver-log mapping."""

from pathlib import Path

from lighthouse.shaders.assemble import Assembled, assemble, builtin_glsl_dir
from lighthouse.shaders.features import Features, program_features

FORWARD_STAGES = ("forward.vert", "forward.frag")
# Screen space: the geometry pass (the surface alone) and the lighting pass (the model and lights).
GEOMETRY_STAGES = ("forward.vert", "deferred/geometry.frag")
LIGHTING_STAGES = ("fullscreen.vert", "deferred/lighting.frag")
# The shadow pass (frame/shadows.py): every object's depth into each view of a light's map.
SHADOW_STAGES = ("shadow/depth.vert", "shadow/depth.frag")


def scene_programs(scene) -> list[tuple[str, tuple[str, str], dict, list[str], Path | None]]:
    """Every distinct program ``scene`` compiles for its objects, in order: (the pass, its stage
    files, its defines, the objects drawn with it, a custom model's file or None); ``render
    --explain`` and ``lighthouse shaders`` list these (an object in screen space has two, the
    geometry and the lighting pass's)."""
    from lighthouse.scene.lights import TABLE as LIGHTS
    from lighthouse.shaders.assemble import defines_key
    from lighthouse.shaders.features import shadow_defines

    programs: dict[tuple, tuple] = {}
    # The shadow pass's depth programs: every object into every view (radial: a cone's or a cube's).
    kinds = {LIGHTS[li.type].shadow.radial for li in scene.lights if li.shadow is not None}
    for radial in sorted(kinds):
        names = [node.name for node in scene.nodes]
        programs[("shadow", radial)] = ("shadow", SHADOW_STAGES, shadow_defines(radial), names, None)
    for node in scene.nodes:
        f = program_features(scene, node)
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
    return list(programs.values())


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
    "scene_programs",
    "search_path",
]
