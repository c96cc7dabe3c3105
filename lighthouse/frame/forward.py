"""The forward pass: every object drawn once with its specialised program into the frame's target.

A scene is planned once (programs compiled, meshes uploaded, every uniform packed to bytes) and the
plan is kept, so re-rendering a scene (the bench, hot reload) only writes bytes and draws.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np

from lighthouse import maths
from lighthouse.frame import user_uniforms
from lighthouse.frame.passes import SHADOW_ATLAS
from lighthouse.frame.plans import Plans
from lighthouse.frame.shadow_fit import shadow_layout
from lighthouse.frame.shadows import SHADOW_UNIT, shadow_values
from lighthouse.frame.space import lighting_space
from lighthouse.frame.uniforms import FORWARD_OPTIONAL, bind, overridden
from lighthouse.gpu.lights import light_texture, pack_lights
from lighthouse.scene import area_methods, material_maps
from lighthouse.scene.ramps import ramp_bands
from lighthouse.scene.resolve import ResolvedScene
from lighthouse.shaders import FORWARD_STAGES, program_set

RAMP_UNIT, ALBEDO_UNIT, LIGHTS_UNIT = 0, 1, 2
LTC_UNIT = 8  # area_method: ltc's table (the user's samplers start after it: user_uniforms.py)


@dataclass(frozen=True, eq=False)
class Draw:
    vao: object
    uniforms: tuple[tuple[object, bytes], ...]  # (uniform, packed value) for what the program uses
    cull: bool
    front: str  # "ccw", or "cw" for a mirrored object (maths.mirrors): which winding faces forward
    textures: tuple[tuple[object, int], ...] = ()  # (texture, unit)
    owned: tuple[object, ...] = ()  # GPU objects of this plan alone (light textures): released with it
    blend: bool = False  # transparent (alpha_mode: blend): composited over what is drawn before it


def _floats(value) -> bytes:
    return np.ascontiguousarray(value, dtype=np.float32).tobytes()


def transform_values(scene: ResolvedScene, node, view: np.ndarray, proj: np.ndarray) -> dict[str, bytes]:
    """Where the vertex stage puts the object: clip space, the lighting space, the eye's buffer."""
    space = lighting_space(scene, node, view)
    return {
        "u_mvp": maths.gl_bytes(proj @ view @ node.matrix),
        "u_to_space": maths.gl_bytes(space.model_to_space),
        "u_normal_to_space": maths.gl_bytes(maths.normal_matrix(space.model_to_space)),
        "u_model_view": maths.gl_bytes(view @ node.matrix),
        "u_normal_to_eye": maths.gl_bytes(maths.normal_matrix(view @ node.matrix)),
    }


def shading_values(scene: ResolvedScene, node, view: np.ndarray) -> dict[str, bytes]:
    """What the light loop and the model read: the eye in the lighting space, the material, the
    model's parameters and the samplers' units (shared by the forward and screen-space passes)."""
    space = lighting_space(scene, node, view)
    toward_viewer = maths.normalize(scene.view.position - scene.view.target)
    m = node.material
    s = node.shading
    g = s.gooch
    values = {
        "u_eye": _floats(space.point(scene.view.position)),
        "u_view_dir": _floats(space.direction(toward_viewer)),
        "u_length_to_world": _floats(space.length_to_world),
        "u_ka": _floats(m.ka),
        "u_kd": _floats(m.kd),
        "u_ks": _floats(m.ks),
        "u_shininess": _floats(m.shininess),
        "u_metallic": _floats(m.metallic),
        "u_roughness": _floats(m.roughness),
        "u_emissive": _floats(m.emissive),
        "u_blinn_exponent": _floats(s.blinn_exponent),
        "u_cel_specular": _floats(s.cel_specular or 0.0),
        "u_gooch_cool": _floats(g.cool),
        "u_gooch_warm": _floats(g.warm),
        "u_gooch_bya": _floats((g.b, g.y, g.alpha, g.beta)),
        "u_ramp": np.int32(RAMP_UNIT).tobytes(),
        "u_lights": np.int32(LIGHTS_UNIT).tobytes(),
        "u_ltc": np.int32(LTC_UNIT).tobytes(),
    }
    if node.ramp is not None:
        edges, bands = ramp_bands(node.ramp)
        values.update({"u_ramp_edges": _floats(edges), "u_ramp_values": _floats(bands)})
    return values


def builtin_values(scene: ResolvedScene) -> dict[str, bytes]:
    """The built-ins of user GLSL (glsl/lib/common.glsl): the scene's time and frame, the image's
    size in pixels and the camera's world position (scene/uniform_values.py BUILTINS: the one list,
    which tests/shaders/test_uniform_handshake.py holds these to); every pass that runs user code
    supplies them."""
    return {
        "u_time": _floats(scene.time),
        "u_frame": np.int32(scene.frame).tobytes(),
        "u_resolution": _floats(scene.render.size),
        "u_camera_position": _floats(scene.view.position),
    }


def surface_values(node) -> dict[str, bytes]:
    """The surface colour: the material's, the albedo map's unit, and the file's other maps'."""
    m = node.material
    return {
        "u_albedo": _floats(m.color),
        "u_albedo_map": np.int32(ALBEDO_UNIT).tobytes(),
        "u_alpha": _floats(m.alpha),
        "u_alpha_cutoff": _floats(m.alpha_cutoff),
        **{k.uniform: np.int32(k.unit).tobytes() for k in material_maps.TABLE.values()},
        "u_occlusion_strength": _floats(node.occlusion_strength),
        "u_normal_scale": _floats(node.normal_scale),
    }


def ltc_textures(cache, features) -> list[tuple[object, int]]:
    """The fitted table an area_method: ltc program reads, at its unit (or nothing)."""
    if features.area_method is None or not area_methods.TABLE[features.area_method].table:
        return []
    return [(cache.ltc(features.ltc_lobe), LTC_UNIT)]


def view_depth(node, view: np.ndarray) -> float:
    """How far in front of the eye the centre of ``node``'s bounding box lies (its eye-space -z)."""
    lo, hi = node.mesh.bounds
    centre = node.matrix @ np.append((lo + hi) / 2.0, 1.0)
    return float(-(view @ centre)[2])


def map_textures(cache, node, features) -> list[tuple[object, int]]:
    """(texture, unit) of each of a mesh file's other maps the program draws (material_maps.py)."""
    out = []
    for kind, image, sampler in node.maps:
        if kind in features.maps:
            k = material_maps.TABLE[kind]
            out.append((cache.albedo(image, sampler, srgb=k.srgb, wide=k.wide), k.unit))
    return out


def _uniform_values(scene: ResolvedScene, node, view: np.ndarray, proj: np.ndarray) -> dict[str, bytes]:
    to_space = lighting_space(scene, node, view).world_to_space
    return {
        **transform_values(scene, node, view, proj),
        **shading_values(scene, node, view),
        **surface_values(node),
        **builtin_values(scene),
        **shadow_values(scene, np.linalg.inv(to_space)),
    }


def scene_light_texture(ctx, scene: ResolvedScene, world_to_space: np.ndarray):
    """The light texture of ``scene`` in a lighting space, with its lights' shadow slots."""
    layout = shadow_layout(scene)
    slots, counts = (None, None) if layout is None else (layout.slots, layout.counts)
    return light_texture(ctx, pack_lights(scene.lights, world_to_space, slots, counts))


def _release(plan: list[Draw]) -> None:
    for draw in plan:
        for obj in draw.owned:
            obj.release()


def supplied_uniforms(scene: ResolvedScene, node) -> dict[str, bytes]:
    """Every uniform value the forward pass supplies for ``node``'s draw (tests/shaders/
    test_uniform_handshake.py checks them against each program variant's active uniforms)."""
    w, h = scene.render.size
    return _uniform_values(scene, node, scene.view.view_matrix(), scene.view.projection_matrix(w / h))


class ForwardPass:
    def __init__(self, res, keep: int = 16) -> None:
        self.ctx, self.programs, self.meshes, self.textures = res.ctx, res.programs, res.meshes, res.textures
        self.plans = Plans(keep, release=_release)

    def programs_for(self, scene: ResolvedScene) -> list[tuple]:
        """(node, features, program) for every node: compiles what the scene needs, once."""
        out = []
        for node in scene.nodes:
            if node.shading.space == "screen":
                continue  # the screen-space passes light it (frame/deferred.py)
            f = program_set(scene).of(node)
            out.append((node, f, self.programs.get(FORWARD_STAGES, f.defines(), f.model_path)))
        return out

    def plan(self, scene: ResolvedScene) -> list[Draw]:
        return self.plans.get(scene, self._build)

    def forget(self, keep: ResolvedScene | None = None) -> None:
        self.plans.forget(keep)

    def _build(self, scene: ResolvedScene) -> list[Draw]:
        w, h = scene.render.size
        view, proj = scene.view.view_matrix(), scene.view.projection_matrix(w / h)
        draws, depths = [], []
        light_textures: dict[bytes, object] = {}  # one per lighting space (world, eye: one for all)
        for node, features, program in self.programs_for(scene):
            values = _uniform_values(scene, node, view, proj)
            to_space = lighting_space(scene, node, view).world_to_space
            key = np.asarray(to_space, np.float64).tobytes()
            if key not in light_textures and scene.lights:
                light_textures[key] = scene_light_texture(self.programs.ctx, scene, to_space)
            stages = " + ".join(FORWARD_STAGES)
            # A custom model is user GLSL too: it may leave out what the light loop reads.
            user = overridden(self.programs) or features.model_file is not None
            uniforms = bind(program, values, FORWARD_OPTIONAL, stages, user)
            given, textures = user_uniforms.pack(scene, node, program, self.textures)
            uniforms = tuple(uniforms + given)
            gpu = self.meshes.get(node.mesh, flat=features.precision == "face")
            if features.cel_method == "ramp":
                textures.append((self.textures.ramp(node.ramp), RAMP_UNIT))
            textures += ltc_textures(self.textures, features)
            if node.albedo is not None:
                textures.append((self.textures.albedo(node.albedo, node.albedo_sampler), ALBEDO_UNIT))
            textures += map_textures(self.textures, node, features)
            if "u_lights" in program:
                textures.append((light_textures[key], LIGHTS_UNIT))
            # A closed mesh's back faces never show; a single-sided material's are not drawn.
            cull = (node.mesh.closed and not features.two_sided) or not node.material.double_sided
            front = "cw" if maths.mirrors(node.matrix) else "ccw"
            blend = features.alpha_blend
            draws.append(Draw(gpu.vao(program), uniforms, cull, front, tuple(textures), blend=blend))
            depths.append(view_depth(node, view) if blend else 0.0)
        # The opaque objects first, in scene order; then the transparent ones, farthest first (by
        # the eye depth of each one's bounding box centre): "over" composites each on what is
        # behind it only where objects do not interpenetrate (bench/blend_order.py measures it).
        order = sorted(range(len(draws)), key=lambda k: (draws[k].blend, -depths[k], k))
        draws = [draws[k] for k in order]
        if draws and light_textures:
            draws[0] = replace(draws[0], owned=tuple(light_textures.values()))
        return draws

    name = "forward"
    covers = True  # draws objects: counted by the frame's nothing-visible query

    @staticmethod
    def wanted(scene: ResolvedScene) -> bool:
        return len(scene.screen_lit) < len(scene.nodes)

    def drop_program(self, program) -> None:
        pass  # its vertex arrays are the mesh cache's (MeshBuffers.drop_program)

    def release(self) -> None:
        self.plans.forget()

    def run(self, scene: ResolvedScene, target, outputs: dict) -> None:
        # The geometry buffer too where a post-process outline reads it (USE_GBUFFER), else colour:
        # a screen-space frame's target has a geometry buffer these programs do not write.
        (target.fbo if scene.post_outline is not None else target.color_only).use()
        plan = self.plan(scene)
        if SHADOW_ATLAS in outputs:  # the shadow pass ran: a shadowed light's lookups read its maps
            outputs[SHADOW_ATLAS].use(SHADOW_UNIT)
        draw_objects(self.ctx, [d for d in plan if not d.blend])
        see_through = [d for d in plan if d.blend]
        if see_through:
            # The colour alone: a transparent surface is not the one a post-process outline traces
            # (the geometry buffer keeps what is behind it); depth tested, not written, so that
            # each shows what is drawn after it too.
            fbo = target.color_only
            fbo.use()
            fbo.depth_mask = False
            ctx = self.ctx
            ctx.blend_func = (ctx.SRC_ALPHA, ctx.ONE_MINUS_SRC_ALPHA, ctx.ONE, ctx.ONE_MINUS_SRC_ALPHA)
            try:
                draw_objects(ctx, see_through, ctx.BLEND)
            finally:
                fbo.depth_mask = True
                ctx.disable(ctx.BLEND)


def draw_objects(ctx, draws: list[Draw], flags: int = 0) -> None:
    """Each object's draw with its uniforms and textures, depth-tested (the forward pass's and
    screen space's geometry pass), with ``flags`` enabled too (the transparent ones' BLEND)."""
    for draw in draws:
        for uniform, data in draw.uniforms:
            uniform.write(data)
        for texture, unit in draw.textures:
            texture.use(unit)
        ctx.enable_only(ctx.DEPTH_TEST | (ctx.CULL_FACE if draw.cull else 0) | flags)
        ctx.front_face = draw.front
        draw.vao.render()
    ctx.front_face = "ccw"
