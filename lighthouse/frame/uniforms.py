"""The uniform handshake between the Python side and the GLSL: one checked rule for every pass.

A pass supplies a value for each name it knows; the program it draws with declares the uniforms its
variant reads. GLSL compilers drop a declared uniform that does not affect the output (a lambert
program has no ``u_ks``), so a supplied name may be missing from the program, but only a name in the
pass's optional set below, each with the reason it may be missing. Any other missing name is an
error (a renamed uniform would otherwise be silently never set), except in a user's GLSL (--glsl, a
scene's ``shaders:``, a custom model's ``shading.glsl``), which may leave out what it does not need.
The other direction (a uniform the program reads that no pass supplies: it would stay 0) is checked
over every built-in variant by tests/shaders/test_uniform_handshake.py, from ``active_uniforms``
and each pass's supplied names.
"""

from __future__ import annotations

from collections.abc import Iterable

from lighthouse.errors import ShaderError
from lighthouse.scene import uniform_values

_MODEL = "read only by the shading models that use it (shading_models.py); dropped by the others"
_NO_LIGHT = "read by the light loop: dropped when the scene has no lights"
# glsl/lib/common.glsl's built-ins for user GLSL: no built-in program reads them.
BUILTINS: dict[str, str] = {
    name: "a built-in of user GLSL (a custom model, --glsl, shaders:): dropped where none reads it"
    for name in uniform_values.BUILTINS
}

# The forward pass (frame/forward.py), by name.
FORWARD_OPTIONAL: dict[str, str] = {
    "u_to_space": "object-space lighting needs no model-to-space matrix (it is the identity)",
    "u_normal_to_space": "object-space lighting needs no normal matrix",
    "u_model_view": "the geometry buffer's eye position: only with a post-process outline (USE_GBUFFER)",
    "u_normal_to_eye": "the geometry buffer's eye normal: only with a post-process outline (USE_GBUFFER)",
    "u_eye": "the perspective view vector: dropped by orthographic views and models without one",
    "u_view_dir": "the orthographic view vector: dropped by perspective views and models without one",
    "u_length_to_world": "attenuation distances in world units: dropped without point or spot lights",
    "u_albedo": "the surface colour: dropped where no term reads it (gooch without lights)",
    "u_lights": _NO_LIGHT,
    "u_ka": _MODEL,
    "u_kd": _MODEL,
    "u_ks": _MODEL,
    "u_shininess": _MODEL,
    "u_metallic": _MODEL,
    "u_roughness": _MODEL,
    "u_emissive": "material.emissive: only where it is not black (USE_EMISSIVE)",
    "u_blinn_exponent": _MODEL,
    "u_cel_specular": "the cel band's threshold: only with shading.cel_specular (USE_CEL_SPECULAR)",
    "u_gooch_cool": _MODEL,
    "u_gooch_warm": _MODEL,
    "u_gooch_bya": _MODEL,
    "u_ramp": "the ramp texture: only with cel_method: ramp (USE_RAMP_TEXTURE)",
    "u_ltc": "the fitted table: only with area_method: ltc on a lobe it serves, under area lights",
    "u_ramp_edges": "the branch chain's bands: only with cel_method: branches (USE_RAMP_BRANCHES)",
    "u_ramp_values": "the branch chain's bands: only with cel_method: branches (USE_RAMP_BRANCHES)",
    "u_albedo_map": "the albedo map's sampler: only with material.albedo_map (USE_ALBEDO_MAP)",
    "u_alpha": "a surface's alpha: only with alpha_mode mask or blend (USE_ALPHA_MASK, USE_ALPHA_BLEND)",
    "u_alpha_cutoff": "a cut-out's threshold: only with material.alpha_mode: mask (USE_ALPHA_MASK)",
    "u_occlusion_map": "a mesh file's occlusion map: only where a part has one (USE_OCCLUSION_MAP)",
    "u_occlusion_strength": "a mesh file's occlusion map: only where a part has one (USE_OCCLUSION_MAP)",
    "u_emissive_map": "a mesh file's emissive map: only where a part has one (USE_EMISSIVE_MAP)",
    "u_metal_rough_map": "a mesh file's metallic-roughness map, under physical (USE_METAL_ROUGH_MAP)",
    "u_normal_map": "a mesh file's normal map: only where a part draws one (USE_NORMAL_MAP)",
    "u_normal_scale": "a mesh file's normal map: only where a part draws one (USE_NORMAL_MAP)",
    **BUILTINS,
}

# Screen space's geometry pass (frame/deferred.py): the forward vertex stage's transforms and the
# surface colour.
GEOMETRY_OPTIONAL: dict[str, str] = {
    "u_to_space": "the eye position: the depth-buffer layouts store none (the depth buffer has it)",
    "u_albedo_map": FORWARD_OPTIONAL["u_albedo_map"],
    "u_alpha": FORWARD_OPTIONAL["u_alpha"],
    "u_alpha_cutoff": FORWARD_OPTIONAL["u_alpha_cutoff"],
    **{
        k: "screen space draws none of a file's other maps (scene/material_maps.py)"
        for k in ("u_occlusion_map", "u_occlusion_strength", "u_emissive_map", "u_metal_rough_map")
    },
    "u_normal_map": FORWARD_OPTIONAL["u_normal_map"],
    "u_normal_scale": FORWARD_OPTIONAL["u_normal_scale"],
    **BUILTINS,
}

# Screen space's lighting pass: the forward pass's shading uniforms, the geometry buffer, the tiles.
_FROM_FORWARD = (
    "u_eye",
    "u_view_dir",
    "u_length_to_world",
    "u_lights",
    "u_ka",
    "u_kd",
    "u_ks",
    "u_shininess",
    "u_metallic",
    "u_roughness",
    "u_emissive",
    "u_blinn_exponent",
    "u_cel_specular",
    "u_gooch_cool",
    "u_gooch_warm",
    "u_gooch_bya",
    "u_ramp",
    "u_ltc",
    "u_ramp_edges",
    "u_ramp_values",
)
LIGHTING_OPTIONAL: dict[str, str] = {
    **{name: FORWARD_OPTIONAL[name] for name in _FROM_FORWARD},
    "u_depth": "the depth buffer: read only by the depth-buffer layouts (f16-depth, oct16-depth)",
    "u_light_tiles": "the per-tile light lists: only with point or spot lights (USE_LIGHT_TILES)",
    "u_inverse_projection": "the position: dropped where nothing reads it (directional lights on a "
    "model with no view vector)",
    "u_gbuffer": "the normal and depth: dropped where nothing reads them (no lights: the ambient alone)",
    **BUILTINS,
}

# Hull and wireframe outlines (frame/outlines.py): the two vertex stages share one set of values.
OUTLINE_OPTIONAL: dict[str, str] = {
    "u_model": "the hull's world-units width (HULL_UNITS_WORLD) alone moves vertices in world space",
    "u_normal_matrix": "the hull's world-units width alone pushes along world normals",
    "u_view_projection": "the hull's world-units width alone projects from world space",
    "u_model_view": "the wireframe and the pixel-width hull work in eye space",
    "u_normal_to_eye": "the pixel-width hull alone pushes along eye normals",
    "u_projection": "the wireframe and the pixel-width hull project from eye space",
    "u_viewport": "pixels to clip space: the pixel-width hull alone",
}

# Post-processing outlines (frame/post.py).
POST_OPTIONAL: dict[str, str] = {
    "u_color": "canny's source image: only the color and luminance sources read the colour",
    "u_gbuffer": "canny's source image: only the depth and normal sources read the geometry buffer",
    "u_depth": "the depth buffer: read only through the depth-buffer layouts (f16-depth, oct16-depth)",
    "u_inverse_projection": "depth to eye depth: only the depth-buffer layouts rebuild it",
}


def active_uniforms(program) -> set[str]:
    """The uniforms (and uniform blocks) the compiled ``program`` keeps: what the driver reports."""
    import moderngl

    return {name for name in program if isinstance(program[name], (moderngl.Uniform, moderngl.UniformBlock))}


def missing(program, supplied: Iterable[str], optional: dict[str, str]) -> list[str]:
    """Supplied names the program lacks that are not allowed to be missing."""
    return sorted(name for name in supplied if name not in program and name not in optional)


def bind(
    program, values: dict, optional: dict[str, str], what: str, overridden: bool = False
) -> list[tuple[object, object]]:
    """(uniform, value) for each supplied name the program has; a missing name outside ``optional``
    is a ShaderError naming ``what`` (the pass's stage files). ``overridden``: the program may come
    from the user's GLSL (--glsl, a scene's shaders:), which may read fewer uniforms than ours, so
    there any supplied name may be missing."""
    wrong = [] if overridden else missing(program, values, optional)
    if wrong:
        raise ShaderError(
            f"{what}: the program declares no uniform {', '.join(wrong)} that the renderer supplies "
            "(renamed in the GLSL? lighthouse/frame/uniforms.py lists those that may be missing)"
        )
    return [(program[name], value) for name, value in values.items() if name in program]


def overridden(programs) -> bool:
    """Whether ``programs`` (a ProgramCache) may assemble user GLSL: it searches roots of its own."""
    return getattr(programs, "search", None) is not None
