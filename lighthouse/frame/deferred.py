"""Screen space: the lecture's fourth lighting space as deferred shading, in two passes.

gbuffer: every screen-lit object drawn once (forward.vert in eye space, deferred/geometry.frag)
into the geometry buffer: its normal, depth and albedo and its index (lib/gbuffer_codec.glsl; the
layout is render.gbuffer, scene/gbuffer_layouts.py). lighting: for each object, one full-screen
triangle scissored to the object's rectangle on screen, lighting the pixels holding its index with
its own program and material (deferred/lighting.frag: the forward pass's model chunks and light
loop, the position rebuilt from the depth), the point and spot lights culled per tile
(frame/light_tiles.py). Both write into the frame's target, whose depth the passes after them
(forward objects in other spaces, outlines) test against.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np

from lighthouse import maths
from lighthouse.errors import RenderError
from lighthouse.frame import user_uniforms
from lighthouse.frame.forward import (
    ALBEDO_UNIT,
    RAMP_UNIT,
    Draw,
    builtin_values,
    draw_objects,
    ltc_textures,
    map_textures,
    scene_light_texture,
    shading_values,
    surface_values,
    transform_values,
)
from lighthouse.frame.light_tiles import TILE_SIZE, listed_lights, tile_lists
from lighthouse.frame.passes import SHADOW_ATLAS
from lighthouse.frame.plans import Plans
from lighthouse.frame.shadows import SHADOW_UNIT, shadow_values
from lighthouse.frame.uniforms import GEOMETRY_OPTIONAL, LIGHTING_OPTIONAL, bind, overridden
from lighthouse.scene.lights import TABLE as LIGHT_TYPES
from lighthouse.scene.resolve import Node, ResolvedScene
from lighthouse.shaders import GEOMETRY_STAGES, LIGHTING_STAGES
from lighthouse.shaders.features import LIGHT_TEXTURE_WIDTH, frame_gbuffer
from lighthouse.shaders.program_set import program_set

LIGHTS_UNIT, GBUFFER_UNIT, ALBEDO_OBJECT_UNIT, DEPTH_UNIT, TILES_UNIT = 2, 3, 4, 5, 6


@dataclass(frozen=True, eq=False)
class LightingDraw:
    vao: object
    uniforms: tuple[tuple[object, bytes], ...]
    scissor: tuple[int, int, int, int] | None  # (x, y, width, height) in GL's pixels; None: all
    textures: tuple[tuple[object, int], ...] = ()
    owned: tuple = ()  # the plan's light and tile textures, released with it


def _index(i: int) -> bytes:
    return np.float32(i).tobytes()


def screen_rect(node: Node, mvp: np.ndarray, size) -> tuple[int, int, int, int] | None:
    """The pixels the object's bounding box can cover, widened by a pixel; None where the box
    reaches behind the eye (the whole frame) or covers it all."""
    w, h = size
    p = node.mesh.positions
    if len(p) == 0:
        return (0, 0, 0, 0)
    lo, hi = p.min(axis=0).astype(np.float64), p.max(axis=0).astype(np.float64)
    corners = np.array(
        [[x, y, z, 1.0] for x in (lo[0], hi[0]) for y in (lo[1], hi[1]) for z in (lo[2], hi[2])]
    )
    clip = corners @ mvp.T
    if (clip[:, 3] <= 1e-9).any():
        return None
    px = (clip[:, :2] / clip[:, 3:4] * 0.5 + 0.5) * (w, h)
    x0, y0 = np.clip(np.floor(px.min(axis=0)) - 1, 0, (w, h)).astype(int)
    x1, y1 = np.clip(np.ceil(px.max(axis=0)) + 1, 0, (w, h)).astype(int)
    return (int(x0), int(y0), int(max(x1 - x0, 0)), int(max(y1 - y0, 0)))


class GeometryPass:
    name = "gbuffer"
    covers = True  # draws objects: counted by the frame's nothing-visible query

    def __init__(self, res) -> None:
        self.ctx, self.programs, self.meshes, self.textures = res.ctx, res.programs, res.meshes, res.textures
        self.plans = Plans(16)
        # id(program) -> (program, every uniform name supplied to it): the handshake test reads it.
        self.supplied: dict[int, tuple[object, set[str]]] = {}

    @staticmethod
    def wanted(scene: ResolvedScene) -> bool:
        return bool(scene.screen_lit)

    def plan(self, scene: ResolvedScene) -> list[Draw]:
        return self.plans.get(scene, self._build)

    def _build(self, scene: ResolvedScene) -> list[Draw]:
        w, h = scene.render.size
        view, proj = scene.view.view_matrix(), scene.view.projection_matrix(w / h)
        draws = []
        for i, node in enumerate(scene.screen_lit):
            features = program_set(scene).of(node)
            program = self.programs.get(GEOMETRY_STAGES, features.geometry_defines())
            t = transform_values(scene, node, view, proj)
            values = {k: t[k] for k in ("u_mvp", "u_to_space", "u_normal_to_space")}
            values.update(surface_values(node), **builtin_values(scene), u_object=_index(i))
            self.supplied.setdefault(id(program), (program, set()))[1].update(values)
            what = " + ".join(GEOMETRY_STAGES)
            uniforms = bind(program, values, GEOMETRY_OPTIONAL, what, overridden(self.programs))
            given, textures = user_uniforms.pack(scene, node, program, self.textures)
            uniforms = tuple(uniforms + given)
            if node.albedo is not None:
                textures.append((self.textures.albedo(node.albedo, node.albedo_sampler), ALBEDO_UNIT))
            textures += map_textures(self.textures, node, features)  # the normal map alone (.screen)
            gpu = self.meshes.get(node.mesh, flat=features.precision == "face")
            # A closed mesh's back faces never show; a single-sided material's are not drawn.
            cull = (node.mesh.closed and not features.two_sided) or not node.material.double_sided
            front = "cw" if maths.mirrors(node.matrix) else "ccw"
            draws.append(Draw(gpu.vao(program), uniforms, cull, front, tuple(textures)))
        return draws

    def run(self, scene: ResolvedScene, target, outputs: dict) -> None:
        target.geometry.use()
        draw_objects(self.ctx, self.plan(scene))

    def forget(self, keep: ResolvedScene | None = None) -> None:
        self.plans.forget(keep)

    def drop_program(self, program) -> None:
        self.supplied.pop(id(program), None)  # its vertex arrays are the mesh cache's

    def release(self) -> None:
        self.plans.forget()


def _release(plan: list[LightingDraw]) -> None:
    for draw in plan:
        for obj in draw.owned:
            obj.release()


class LightingPass:
    name = "lighting"
    covers = False

    def __init__(self, res) -> None:
        self.ctx, self.programs, self.textures = res.ctx, res.programs, res.textures
        self.plans = Plans(16, release=_release)
        self._vaos: dict[int, object] = {}
        self.supplied: dict[int, tuple[object, set[str]]] = {}  # as GeometryPass.supplied
        self.tile_size = TILE_SIZE  # the bench sweeps it; the lists widen it where they overflow

    @staticmethod
    def wanted(scene: ResolvedScene) -> bool:
        return bool(scene.screen_lit)

    def plan(self, scene: ResolvedScene) -> list[LightingDraw]:
        return self.plans.get(scene, self._build)

    def _vao(self, program):
        vao = self._vaos.get(id(program))
        if vao is None:
            vao = self._vaos[id(program)] = self.ctx.vertex_array(program, [])
        return vao

    def _tiles(self, scene: ResolvedScene, view: np.ndarray, proj: np.ndarray):
        """The tile lists' texture and its uniforms; the tile widened until the lists fit."""
        listed, ranges = listed_lights(scene.lights)
        eye = np.array([maths.transform_point(view, li.position) for li in listed]).reshape(-1, 3)
        rows_max = int(self.ctx.info["GL_MAX_TEXTURE_SIZE"])
        tile = self.tile_size
        while True:
            texels, tiles_x = tile_lists(eye, ranges, proj, scene.render.size, tile)
            if len(texels) // LIGHT_TEXTURE_WIDTH <= rows_max:
                break
            tile *= 2  # coarser tiles, shorter lists
        tex = self.ctx.texture(
            (LIGHT_TEXTURE_WIDTH, len(texels) // LIGHT_TEXTURE_WIDTH), 1, texels.tobytes(), dtype="i4"
        )
        tex.filter = (self.ctx.NEAREST, self.ctx.NEAREST)
        tex.repeat_x = tex.repeat_y = False
        values = {"u_tiles_x": np.int32(tiles_x).tobytes(), "u_tile_size": np.int32(tile).tobytes()}
        return tex, values

    def _build(self, scene: ResolvedScene) -> list[LightingDraw]:
        size = tuple(scene.render.size)
        view, proj = scene.view.view_matrix(), scene.view.projection_matrix(size[0] / size[1])
        layout = frame_gbuffer(scene)
        if len(scene.screen_lit) > layout.max_objects:  # parts of mesh files add objects after validation
            raise RenderError(
                f"{scene.file.path}: {len(scene.screen_lit)} screen-lit objects, more than the "
                f"{layout.name} geometry buffer's {layout.max_objects}: use render.gbuffer: f32 or auto"
            )
        owned, shared = (
            [],
            {
                "u_gbuffer": np.int32(GBUFFER_UNIT).tobytes(),
                "u_albedo_object": np.int32(ALBEDO_OBJECT_UNIT).tobytes(),
                "u_depth": np.int32(DEPTH_UNIT).tobytes(),
                "u_inverse_projection": maths.gl_bytes(np.linalg.inv(proj)),
                "u_light_tiles": np.int32(TILES_UNIT).tobytes(),
            },
        )
        shared_textures = []
        if scene.lights:
            lights = scene_light_texture(self.ctx, scene, view)
            owned.append(lights)
            shared_textures.append((lights, LIGHTS_UNIT))
        if any(LIGHT_TYPES[li.type].tiled for li in scene.lights):  # tiles list only the ranged types
            tiles, tile_values = self._tiles(scene, view, proj)
            owned.append(tiles)
            shared_textures.append((tiles, TILES_UNIT))
            shared.update(tile_values)
        draws = []
        for i, node in enumerate(scene.screen_lit):
            features = program_set(scene).of(node)
            program = self.programs.get(LIGHTING_STAGES, features.lighting_defines(), features.model_path)
            values = {
                **shading_values(scene, node, view),
                **builtin_values(scene),
                **shared,
                "u_object": _index(i),
                **shadow_values(scene, np.linalg.inv(view)),
            }
            self.supplied.setdefault(id(program), (program, set()))[1].update(values)
            what = " + ".join(LIGHTING_STAGES)
            # A custom model is user GLSL too: it may leave out what the light loop reads.
            user = overridden(self.programs) or features.model_file is not None
            uniforms = bind(program, values, LIGHTING_OPTIONAL, what, user)
            given, textures = user_uniforms.pack(scene, node, program, self.textures)
            uniforms = tuple(uniforms + given)
            textures = list(shared_textures) + textures
            if features.cel_method == "ramp":
                textures.append((self.textures.ramp(node.ramp), RAMP_UNIT))
            textures += ltc_textures(self.textures, features)
            mvp = proj @ view @ node.matrix
            draws.append(
                LightingDraw(self._vao(program), uniforms, screen_rect(node, mvp, size), tuple(textures))
            )
        if draws:
            draws[0] = replace(draws[0], owned=tuple(owned))  # released with the plan
        else:
            for obj in owned:  # no object to light: nothing keeps them
                obj.release()
        return draws

    def run(self, scene: ResolvedScene, target, outputs: dict) -> None:
        ctx = self.ctx
        draws = self.plan(scene)
        target.lighting.use()
        target.gbuffer_texture.use(GBUFFER_UNIT)
        target.albedo_texture.use(ALBEDO_OBJECT_UNIT)
        if target.depth_texture is not None:
            target.depth_texture.use(DEPTH_UNIT)
        if SHADOW_ATLAS in outputs:  # as the forward pass
            outputs[SHADOW_ATLAS].use(SHADOW_UNIT)
        ctx.enable_only(0)  # no depth test: the geometry pass decided what each pixel shows
        try:
            for draw in draws:
                if draw.scissor is not None and (draw.scissor[2] == 0 or draw.scissor[3] == 0):
                    continue  # off screen
                for uniform, data in draw.uniforms:
                    uniform.write(data)
                for texture, unit in draw.textures:
                    texture.use(unit)
                ctx.scissor = draw.scissor
                draw.vao.render(vertices=3)
        finally:
            ctx.scissor = None

    def forget(self, keep: ResolvedScene | None = None) -> None:
        self.plans.forget(keep)

    def drop_program(self, program) -> None:
        self.supplied.pop(id(program), None)
        vao = self._vaos.pop(id(program), None)
        if vao is not None:
            vao.release()

    def release(self) -> None:
        self.plans.forget()
        for vao in self._vaos.values():
            vao.release()
        self._vaos.clear()
