"""The shadow pass: each shadowed light's depth map, drawn before the lighting passes.

One depth texture (the atlas) holds every view of the scene's shadow maps in a tile of its own
(frame/shadow_fit.py fits and places them): a directional or spot light one view, a point light
its six cube faces. Every object is drawn into every view (both faces: an open mesh casts from
either side) with shadow/depth.vert + shadow/depth.frag. The forward pass and screen space's
lighting pass bind the atlas (SHADOW_UNIT) and read it in glsl/lib/shadows.glsl with the views'
uniforms from ``shadow_values``. A scene with no shadowed light runs no shadow pass and compiles
no shadow code (USE_SHADOWS is absent from its programs).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from lighthouse import limits, maths
from lighthouse.frame.plans import Plans
from lighthouse.frame.shadow_fit import ShadowLayout, shadow_layout
from lighthouse.scene import samplers
from lighthouse.scene.resolve import ResolvedScene
from lighthouse.shaders import SHADOW_STAGES
from lighthouse.shaders.features import shadow_defines

SHADOW_UNIT = 7  # below the user samplers' 8; the forward pass uses 0-2, the lighting pass 2-6


def _floats(value) -> bytes:
    return np.ascontiguousarray(value, dtype=np.float32).tobytes()


def shadow_values(scene: ResolvedScene, space_to_world: np.ndarray) -> dict[str, bytes]:
    """The lookup's uniforms (lib/shadows.glsl) for a program lighting in a space whose points go
    to world by ``space_to_world``; empty without shadows."""
    layout = shadow_layout(scene)
    if layout is None:
        return {}
    v = layout.views
    return {
        "u_shadow_atlas": np.int32(SHADOW_UNIT).tobytes(),
        "u_shadow_matrix": b"".join(maths.gl_bytes(view.matrix) for view in v),
        "u_shadow_origin": _floats([view.origin for view in v]),
        "u_shadow_rect": _floats([(*view.corner, view.resolution, view.kernel) for view in v]),
        "u_shadow_bias": _floats([(*view.bias, view.texel) for view in v]),
        "u_space_to_world": maths.gl_bytes(space_to_world),
        "u_normal_space_to_world": maths.gl_bytes(maths.normal_matrix(space_to_world)),
    }


def atlas_bytes(layout: ShadowLayout) -> int:
    return layout.size[0] * layout.size[1] * 4


@dataclass(frozen=True, eq=False)
class ShadowPlan:
    layout: ShadowLayout
    fbo: object
    atlas: object
    draws: dict[bool, tuple[tuple[object, bytes], ...]]  # radial or not: (vertex array, u_model) per object

    def release(self) -> None:
        self.fbo.release()
        self.atlas.release()


class ShadowPass:
    name = "shadow"
    covers = False  # it draws into its own maps, not the frame

    def __init__(self, res) -> None:
        self.ctx, self.programs, self.meshes, self.textures = res.ctx, res.programs, res.meshes, res.textures
        # An atlas is large (a point light's six 2048^2 faces: 100 MB): keep the latest two.
        self.plans = Plans(2, release=lambda plan: plan[0].release())

    @staticmethod
    def wanted(scene: ResolvedScene) -> bool:
        return shadow_layout(scene) is not None

    def plan(self, scene: ResolvedScene) -> list[ShadowPlan]:
        return self.plans.get(scene, self._build)

    def _build(self, scene: ResolvedScene) -> list[ShadowPlan]:
        layout = shadow_layout(scene)
        need = atlas_bytes(layout)
        room = int(self.ctx.info["GL_MAX_TEXTURE_SIZE"])
        if need > limits.MAX_SHADOW_ATLAS_BYTES or max(layout.size) > room:
            k = layout.views[-1].light
            raise scene.file.source.error(
                ("lights", k, "shadow"),
                f"the shadow maps need a {layout.size[0]}x{layout.size[1]} atlas ({need / 2**20:.0f} MiB; "
                f"at most {limits.MAX_SHADOW_ATLAS_BYTES / 2**20:.0f} MiB and {room} a side): lower "
                "shadow.resolution or cast fewer shadows",
            )
        atlas = self.ctx.depth_texture(layout.size)
        atlas.compare_func = ""  # read as depth values: lib/shadows.glsl compares them itself
        atlas.filter = (self.ctx.NEAREST, self.ctx.NEAREST)
        atlas.repeat_x = atlas.repeat_y = False
        fbo = self.ctx.framebuffer(depth_attachment=atlas)
        draws = {}
        for radial in {v.origin[3] > 0 for v in layout.views}:
            draws[radial] = tuple(self._draw(n, radial) for n in scene.nodes)
        return [ShadowPlan(layout, fbo, atlas, draws)]

    def _draw(self, node, radial: bool) -> tuple:
        """(program, vertex array, model matrix, a cut-out's (values, texture) or None)."""
        mask = node.material.alpha_mode == "mask"
        mapped = mask and node.albedo is not None
        mirror = samplers.mirrored(node.material.albedo_wrap) if mapped else None
        program = self.programs.get(SHADOW_STAGES, shadow_defines(radial, mask, mapped, mirror))
        vao = self.meshes.get(node.mesh, flat=False).vao(program)
        cut = None
        if mask:
            from lighthouse.frame.forward import ALBEDO_UNIT  # forward imports this module

            m = node.material
            values = {"u_alpha": _floats(m.alpha), "u_alpha_cutoff": _floats(m.alpha_cutoff)}
            texture = self.textures.albedo(node.albedo, node.albedo_sampler) if mapped else None
            if mapped:
                values["u_albedo_map"] = np.int32(ALBEDO_UNIT).tobytes()
            cut = (values, texture, ALBEDO_UNIT)
        return program, vao, maths.gl_bytes(node.matrix), cut

    def run(self, scene: ResolvedScene, target, outputs: dict) -> None:
        from lighthouse.frame.passes import SHADOW_ATLAS

        ctx = self.ctx
        plan = self.plan(scene)[0]
        viewport = ctx.viewport
        plan.fbo.use()
        plan.fbo.clear(depth=1.0)
        ctx.enable_only(ctx.DEPTH_TEST)  # no culling: both faces cast
        for view in plan.layout.views:
            ctx.viewport = (*view.corner, view.resolution, view.resolution)
            radial = view.origin[3] > 0
            light, origin, current = maths.gl_bytes(view.matrix), _floats(view.origin), None
            for program, vao, model, cut in plan.draws[radial]:
                if program is not current:  # the view's values once a program (most share one)
                    program["u_light_matrix"].write(light)
                    if radial:
                        program["u_origin"].write(origin)
                    current = program
                program["u_model"].write(model)
                if cut is not None:
                    values, texture, unit = cut
                    for name, value in values.items():
                        program[name].write(value)
                    if texture is not None:
                        texture.use(unit)
                vao.render()
        ctx.viewport = viewport
        outputs[SHADOW_ATLAS] = plan.atlas  # the lighting passes read it

    def forget(self, keep: ResolvedScene | None = None) -> None:
        self.plans.forget(keep)

    def drop_program(self, program) -> None:
        pass  # its vertex arrays are the mesh cache's

    def release(self) -> None:
        self.plans.forget()
