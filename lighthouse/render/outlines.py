"""Outline passes drawn as second geometry passes over the shaded objects (the lecture's method 1).

hull: the object again with front faces culled, pushed out along hull normals by a width in
pixels (constant on screen) or world units, in a solid colour: a rim shows around the object.
wireframe: the back faces as lines over the object, pulled toward the eye by a polygon offset so
that they win against the surface they lie on; the silhouette and open edges show.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from lighthouse import maths
from lighthouse.render.plans import Plans
from lighthouse.scene.resolve import Node, ResolvedScene
from lighthouse.shaders.features import outline_features

HULL_STAGES = ("outline/hull.vert", "outline/solid.frag")
WIRE_STAGES = ("outline/wire.vert", "outline/solid.frag")


@dataclass(frozen=True, eq=False)
class OutlineDraw:
    method: str
    vao: object
    uniforms: tuple[tuple[object, bytes], ...]
    width: float


def _f32(value) -> bytes:
    return np.ascontiguousarray(value, dtype=np.float32).tobytes()


class OutlinePass:
    """Every hull and wireframe outline of a scene, planned once per scene like the forward pass."""

    def __init__(self, programs, meshes) -> None:
        self.programs = programs
        self.meshes = meshes
        self.plans = Plans(keep=1)  # one scene at a time is enough here

    @staticmethod
    def wanted(scene: ResolvedScene) -> bool:
        return any(n.outline is not None for n in scene.nodes)

    def _draw(self, scene: ResolvedScene, node: Node, vp: np.ndarray) -> OutlineDraw:
        o = node.outline
        features = outline_features(node)
        stages = HULL_STAGES if o.method == "hull" else WIRE_STAGES
        program = self.programs.get(stages, features)
        gpu = self.meshes.get(node.mesh, flat=False)
        values = {
            "u_model": maths.gl_bytes(node.matrix),
            "u_normal_matrix": maths.gl_bytes(maths.normal_matrix(node.matrix)),
            "u_view_projection": maths.gl_bytes(vp),
            "u_mvp": maths.gl_bytes(vp @ node.matrix),
            "u_width": _f32(o.width),
            "u_viewport": _f32(scene.render.size),
            "u_color": _f32(o.color),
        }
        uniforms = tuple((program[k], v) for k, v in values.items() if k in program)
        vao = gpu.hull_vao(program) if o.method == "hull" else gpu.vao(program)
        return OutlineDraw(o.method, vao, uniforms, o.width)

    def plan(self, scene: ResolvedScene) -> list[OutlineDraw]:
        return self.plans.get(scene, self._build)

    def forget(self, keep: ResolvedScene | None = None) -> None:
        self.plans.forget(keep)

    def _build(self, scene: ResolvedScene) -> list[OutlineDraw]:
        w, h = scene.render.size
        vp = scene.view.projection_matrix(w / h) @ scene.view.view_matrix()
        return [self._draw(scene, n, vp) for n in scene.nodes if n.outline is not None]

    def run(self, ctx, scene: ResolvedScene) -> None:
        for d in self.plan(scene):
            for uniform, data in d.uniforms:
                uniform.write(data)
            ctx.enable_only(ctx.DEPTH_TEST | ctx.CULL_FACE)
            ctx.cull_face = "front"
            if d.method == "wireframe":
                ctx.wireframe = True
                ctx.line_width = d.width
                ctx.polygon_offset = (-1.0, -4.0)
                ctx.depth_func = "<="
            d.vao.render()
            ctx.cull_face = "back"
            ctx.wireframe = False
            ctx.polygon_offset = (0.0, 0.0)
            ctx.depth_func = "<"
