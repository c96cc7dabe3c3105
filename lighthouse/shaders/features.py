"""The one function that turns (scene, object) into a program's features; the ``#define`` block
and the program cache key are both derived from the result, never written out twice."""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

from lighthouse.scene import area_methods, gbuffer_layouts, material_maps, samplers
from lighthouse.scene.custom_model import ModelFile
from lighthouse.scene.lights import TABLE as LIGHTS
from lighthouse.scene.lights import shadow_views as light_views
from lighthouse.scene.ramps import RAMP_SIZE, ramp_bands
from lighthouse.scene.resolve import Node, ResolvedScene
from lighthouse.scene.shading_models import TABLE as SHADING_MODELS
from lighthouse.shaders import ltc
from lighthouse.shaders.assemble import defines_key
from lighthouse.shaders.light_defines import light_defines

# Attribute locations shared by every program and every vertex buffer layout (gpu/meshes.py).
POSITION_LOC, NORMAL_LOC, UV_LOC = 0, 1, 2
COLOR_LOC = 3  # a mesh file's vertex colours (USE_VERTEX_COLOR)
TANGENT_LOC = 4  # a normal map's tangent frame (USE_NORMAL_MAP)
UV2_LOC = 5  # a second set of texture coordinates, which some of a file's maps read (USE_UV2)
# Texels a row of the light texture (lib/lights_pars.glsl; written by gpu/lights.py): the GL 3.3
# minimum of GL_MAX_TEXTURE_SIZE, so any driver takes it.
LIGHT_TEXTURE_WIDTH = 1024


def _macro(value: str) -> str:
    return value.upper().replace("-", "_")


@dataclass(frozen=True)
class Features:
    """What one object's forward program must be able to do; nothing more is compiled."""

    model: str
    precision: str
    space: str
    two_sided: bool
    orthographic: bool
    light_counts: tuple[tuple[str, int], ...] = ()  # (type, lights of it): scene/lights/ names
    albedo_map: bool = False
    vertex_color: bool = False  # the mesh has per-vertex colours multiplying the albedo
    emissive: bool = False  # material.emissive is not black: added after lighting
    alpha_mask: bool = False  # material.alpha_mode: mask, a cut-out below alpha_cutoff
    alpha_blend: bool = False  # material.alpha_mode: blend, its alpha the fragment's (frame/forward.py)
    maps: tuple[str, ...] = ()  # the file's other maps (scene/material_maps.py) this part draws
    second_maps: tuple[str, ...] = ()  # those of them that read the second set of coordinates
    # (a map's macro, (u, v) mirrored) for each map a mirrored repeat folds (lib/wrap.glsl)
    mirrors: tuple[tuple[str, tuple[bool, bool]], ...] = ()
    cel_method: str | None = None  # "ramp" or "branches" for the ramp models
    ramp_bands: int = 0  # bands of the ramp, for the branch method's chain
    cel_specular: bool = False
    gooch_reserialize: bool = False
    gbuffer: bool = False  # write normals and depth for a post-process outline
    gbuffer_layout: str | None = None  # the frame's geometry-buffer layout, where it has one
    skip_renormalize: bool = False  # debug: a failure mode measured by the stability suite
    model_file: ModelFile | None = None  # shading.model: custom's file (assembled into the program)
    area_method: str | None = None  # the area-light specular of the model's lobe, where it has area lights
    area_samples: int = 0  # area_method: sampled: point lights an area light
    shadow_views: int = 0  # views of the scene's shadow maps (lights[].shadow; frame/shadow_fit.py)

    @property
    def ltc_lobe(self) -> str | None:
        """The fitted table an ltc program reads: its model's lobe (scene/area_methods.py)."""
        return area_methods.lobe(SHADING_MODELS[self.model])

    @property
    def model_path(self) -> Path | None:
        """The custom model's file, which the assembler puts into lib/custom.glsl (None: no model file)."""
        return None if self.model_file is None else self.model_file.path

    def defines(self) -> dict[str, str | None]:
        d: dict[str, str | None] = {
            SHADING_MODELS[self.model].macro: None,
            f"PRECISION_{_macro(self.precision)}": None,
            f"SPACE_{_macro(self.space)}": None,
            **light_defines(dict(self.light_counts), self.shadow_views > 0),
            "LIGHT_TEXTURE_WIDTH": str(LIGHT_TEXTURE_WIDTH),
            "POSITION_LOC": str(POSITION_LOC),
            "NORMAL_LOC": str(NORMAL_LOC),
            "UV_LOC": str(UV_LOC),
        }
        if self.model_file is not None:  # its digest: two files (or one edited) are two programs
            d["CUSTOM_MODEL_FILE"] = self.model_file.define
        if self.shadow_views:  # only then: a scene without shadows keeps its programs (and keys)
            d.update({"USE_SHADOWS": None, "NUM_SHADOW_VIEWS": str(self.shadow_views)})
        if self.vertex_color:  # only then: every other program keeps its define block (and key)
            d["COLOR_LOC"] = str(COLOR_LOC)
        if self.cel_method == "ramp":
            d.update({"USE_RAMP_TEXTURE": None, "RAMP_SIZE": str(RAMP_SIZE)})
        elif self.cel_method == "branches":
            d.update({"USE_RAMP_BRANCHES": None, "NUM_RAMP_BANDS": str(self.ramp_bands)})
        flags = {
            "USE_TWO_SIDED": self.two_sided,
            "PROJECTION_ORTHOGRAPHIC": self.orthographic,
            "USE_ALBEDO_MAP": self.albedo_map,
            "USE_VERTEX_COLOR": self.vertex_color,
            "USE_EMISSIVE": self.emissive,
            "USE_ALPHA_MASK": self.alpha_mask,
            "USE_ALPHA_BLEND": self.alpha_blend,
            "USE_CEL_SPECULAR": self.cel_specular,
            "GOOCH_RESERIALIZE": self.gooch_reserialize,
            "USE_GBUFFER": self.gbuffer,
            "SKIP_RENORMALIZE": self.skip_renormalize,
        }
        d.update({k: None for k, on in flags.items() if on})
        if self.albedo_map or self.maps:  # the texture coordinates, for whichever map reads them
            d["USE_UV"] = None
        values = [k for k in self.maps if not material_maps.TABLE[k].normal]
        if values:  # read into values before the light loop (lib/material_maps.glsl)
            d.update({"USE_MATERIAL_MAPS": None, **{material_maps.TABLE[k].macro: None for k in values}})
        if self.second_maps:  # each such map's own define: it samples at the second set
            d.update({"USE_UV2": None, "UV2_LOC": str(UV2_LOC)})
            d.update({f"{material_maps.TABLE[k].macro}_UV2": None for k in self.second_maps})
        d.update(mirror_defines(self.mirrors))
        if "normal" in self.maps:  # the surface's normal itself (lib/fragment_surface.glsl)
            d.update({material_maps.TABLE["normal"].macro: None, "TANGENT_LOC": str(TANGENT_LOC)})
        if self.gbuffer_layout is not None:
            d[gbuffer_layouts.TABLE[self.gbuffer_layout].macro] = None
        if self.area_method is not None:
            d[area_methods.TABLE[self.area_method].macro] = None
            if area_methods.TABLE[self.area_method].samples:
                d["AREA_SAMPLES_SIDE"] = str(math.isqrt(self.area_samples))
            if area_methods.TABLE[self.area_method].table:
                d.update(ltc.defines(self.ltc_lobe))
        return d

    def _surface_keys(self) -> set[str]:
        """The defines of the surface a pixel shows (its normal, albedo, attributes): screen space's
        geometry pass compiles these alone, its lighting pass everything but these."""
        return {
            f"PRECISION_{_macro(self.precision)}",
            "USE_TWO_SIDED",
            "USE_ALBEDO_MAP",
            "USE_UV",
            "USE_VERTEX_COLOR",
            "USE_ALPHA_MASK",
            "USE_NORMAL_MAP",
            "USE_ALBEDO_MAP_MIRROR",
            "USE_NORMAL_MAP_MIRROR",
            "SKIP_RENORMALIZE",
            "POSITION_LOC",
            "NORMAL_LOC",
            "UV_LOC",
            "COLOR_LOC",
            "TANGENT_LOC",
        }

    def geometry_defines(self) -> dict[str, str | None]:
        """Screen space's geometry pass (forward.vert + deferred/geometry.frag): the surface, the
        space and the layout, so objects of every model and light share its programs."""
        keep = self._surface_keys() | {"SPACE_SCREEN", gbuffer_layouts.TABLE[self.gbuffer_layout].macro}
        return {k: v for k, v in self.defines().items() if k in keep}

    def lighting_defines(self) -> dict[str, str | None]:
        """Screen space's lighting pass (fullscreen.vert + deferred/lighting.frag): the model and the
        lights, with the per-tile light lists; none of the surface's inputs (they are stored)."""
        drop = self._surface_keys()
        terminator = (
            f"{gbuffer_layouts.TABLE[self.gbuffer_layout].terminator:.1e}"  # the stored normal's precision
        )
        return {
            **{k: v for k, v in self.defines().items() if k not in drop},
            "USE_LIGHT_TILES": None,
            "TERMINATOR_EPS": terminator,
        }

    @property
    def key(self) -> tuple:
        return defines_key(self.defines())


def program_features(scene: ResolvedScene, node: Node) -> Features:
    counts = scene.light_counts
    s = node.shading
    m = SHADING_MODELS[s.model]
    layout = frame_gbuffer(scene) if scene.post_outline is not None or s.space == "screen" else None
    return Features(
        model=s.model,
        precision=s.precision,
        space=s.space,
        light_counts=tuple(counts.items()),
        # Back faces of a closed mesh never show: two-sided lighting there would be wasted work.
        two_sided=s.two_sided and not node.mesh.closed and node.material.double_sided,
        orthographic=scene.view.camera.projection == "orthographic",
        albedo_map=node.albedo is not None,
        vertex_color=node.mesh.colors is not None,
        emissive=any(c > 0 for c in node.material.emissive),
        alpha_mask=node.material.alpha_mode == "mask",
        alpha_blend=node.material.alpha_mode == "blend",
        maps=(maps := drawn_maps(node)),
        second_maps=tuple(k for k in node.second_maps if k in maps),
        mirrors=map_mirrors(node, maps),
        cel_method=s.cel_method if m.ramp else None,
        ramp_bands=len(ramp_bands(node.ramp)[0]) if m.ramp and s.cel_method == "branches" else 0,
        cel_specular=m.specular == "band" and s.cel_specular is not None,
        gooch_reserialize=m.gooch and s.gooch.reserialize,
        gbuffer=scene.post_outline is not None and s.space != "screen",
        gbuffer_layout=None if layout is None else layout.name,
        skip_renormalize=not s.renormalize and s.precision == "fragment",
        model_file=node.model_file,
        area_method=area if (area := _area_method(scene, node)) else None,
        area_samples=s.area_samples if area == "sampled" else 0,
        shadow_views=shadow_views(scene),
    )


def drawn_maps(node: Node) -> tuple[str, ...]:
    """The file's other maps a part's program draws: an emissive map scales the emissive factor,
    so with a black factor it adds nothing and is not compiled."""
    glows = any(c > 0 for c in node.material.emissive)
    return tuple(k for k, _, _ in node.maps if k != "emissive" or glows)


ALBEDO_MACRO = "USE_ALBEDO_MAP"


def map_mirrors(node: Node, maps: tuple[str, ...]) -> tuple[tuple[str, tuple[bool, bool]], ...]:
    """(macro, (u, v) mirrored) of the albedo map and each drawn map whose wrap mirrors an axis."""
    wrapped = [(ALBEDO_MACRO, node.material.albedo_wrap)] if node.albedo is not None else []
    wrapped += [(material_maps.TABLE[k].macro, wrap) for k, _, wrap in node.maps if k in maps]
    return tuple((macro, m) for macro, wrap in wrapped if (m := samplers.mirrored(wrap)) is not None)


def mirror_defines(mirrors) -> dict[str, str]:
    """<MACRO>_MIRROR, bvec2(u, v) mirrored, for each folded map (lib/wrap.glsl)."""
    return {f"{macro}_MIRROR": f"bvec2({str(u).lower()}, {str(v).lower()})" for macro, (u, v) in mirrors}


def _area_method(scene: ResolvedScene, node: Node) -> str | None:
    """shading.area_method where it matters: a model whose lobe the method computes (the Phong
    family; ltc: physical too), lit by a rect or disk light."""
    method = area_methods.TABLE[node.shading.area_method]
    has_lobe = area_methods.lobe(SHADING_MODELS[node.shading.model]) in method.lobes
    return method.name if has_lobe and any(LIGHTS[li.type].area for li in scene.lights) else None


def shadow_views(scene: ResolvedScene) -> int:
    """The views of the scene's shadow maps: a cube's six faces, a directional light's cascades (as
    many as its fit took: frame/shadow_fit.py), or one."""
    if not any(light_views(li) for li in scene.lights):
        return 0
    from lighthouse.frame.shadow_fit import shadow_layout  # the frame's: it reads the programs

    return len(shadow_layout(scene).views)


def frame_gbuffer(scene: ResolvedScene) -> gbuffer_layouts.Layout | None:
    """The frame's geometry-buffer layout: screen space's (render.gbuffer), f32 where only a
    post-process outline reads one (the forward pass writes it), None where nothing does."""
    if scene.screen_lit:
        return gbuffer_layouts.chosen(scene.render.gbuffer, len(scene.screen_lit))
    return gbuffer_layouts.TABLE["f32"] if scene.post_outline is not None else None


def shadow_defines(
    radial: bool, mask: bool = False, albedo_map: bool = False, mirror: tuple[bool, bool] | None = None
) -> dict[str, str | None]:
    """Defines of the shadow pass's depth program (shadow/depth.vert + .frag): the position, and
    SHADOW_RADIAL for a spot or point light's views (the distance to the light as the depth); a
    cut-out (USE_ALPHA_MASK) casts only where it is drawn, reading its map's alpha (``mirror``: the
    map's mirrored axes, samplers.mirrored)."""
    d = {"POSITION_LOC": str(POSITION_LOC), **({"SHADOW_RADIAL": None} if radial else {})}
    if mask:
        d["USE_ALPHA_MASK"] = None
        if albedo_map:
            d.update({"USE_ALBEDO_MAP": None, "UV_LOC": str(UV_LOC)})
            d.update(mirror_defines([(ALBEDO_MACRO, mirror)] if mirror else []))
    return d


def outline_features(node: Node) -> dict[str, str | None]:
    """Defines of a node's outline program (hull or wireframe)."""
    d: dict[str, str | None] = {"POSITION_LOC": str(POSITION_LOC), "NORMAL_LOC": str(NORMAL_LOC)}
    if node.outline is not None and node.outline.method == "hull" and node.outline.units == "world":
        d["HULL_UNITS_WORLD"] = None
    return d
