"""Outline passes drawn as second geometry passes over the shaded objects (the lecture's method 1).

hull: the object again with front faces culled, pushed out along hull normals by a width in
pixels (constant on screen) or world units, in a solid colour: a rim shows around the object.
wireframe: the view's silhouette edges (between a face toward the eye and one away from it) and
open edges as lines of the width, pulled toward the eye in the vertex stage (glsl/outline/wire.vert
says by how much) so that they win against the face beside them but not against surfaces in front.
Only those edges: drawing every back face's lines (the textbook way) also draws the lines of back
faces seen through a hole in an open mesh, and polygon offset's slope term is undefined on a
triangle of no area on screen (the teapot's pole: llvmpipe's offset then passes every depth test).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from lighthouse import maths
from lighthouse.frame.plans import Plans
from lighthouse.frame.uniforms import OUTLINE_OPTIONAL, bind, overridden
from lighthouse.scene.geometry import MeshData
from lighthouse.scene.resolve import Node, ResolvedScene
from lighthouse.shaders.features import outline_features

HULL_STAGES = ("outline/hull.vert", "outline/solid.frag")
WIRE_STAGES = ("outline/wire.vert", "outline/solid.frag")
# A face whose area is below this share of its longest edge squared (a sliver, such as the ring of
# 1e-4 radius at a lathed pole) has no reliable side toward the eye: it decides no silhouette.
SLIVER = 1e-3


@dataclass(frozen=True, eq=False)
class OutlineDraw:
    method: str
    vao: object
    uniforms: tuple[tuple[object, bytes], ...]
    width: float
    front: str = "ccw"  # "cw" for a mirrored object: the hull culls the faces that face the eye
    owned: tuple = ()  # GPU objects of this plan alone (the wireframe's edge buffer), released with it


def _f32(value) -> bytes:
    return np.ascontiguousarray(value, dtype=np.float32).tobytes()


def wire_edges(mesh: MeshData, viewer: np.ndarray) -> np.ndarray:
    """Silhouette and open edges of ``mesh`` seen from ``viewer`` (model space, homogeneous: the eye
    (x, y, z, 1), or the direction toward an orthographic eye (x, y, z, 0)), as line vertices
    (2 per edge) of (position, normal of the face beside the edge that faces the eye), float32.
    Vertices at one position (seams, split normals) are one; sliver faces are nobody's neighbour."""
    p = mesh.positions.astype(np.float64)
    faces = mesh.faces.astype(np.int64)
    scale = max(float(np.abs(p).max(initial=0.0)), 1e-12)
    weld = np.unique(np.round(p / scale * 1e6).astype(np.int64), axis=0, return_inverse=True)[1].reshape(-1)
    tri = p[faces]
    normal = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
    longest2 = ((tri - np.roll(tri, -1, axis=1)) ** 2).sum(-1).max(axis=1)
    solid = np.einsum("ij,ij->i", normal, normal) > (SLIVER * longest2) ** 2
    to_eye = viewer[:3] - viewer[3] * tri.mean(axis=1)
    front = solid & (np.einsum("ij,ij->i", normal, to_eye) > 0)
    back = solid & ~front
    corners = faces[:, [0, 1, 1, 2, 2, 0]].reshape(-1, 2)  # slot s: an edge of face s // 3
    welded = np.sort(weld[corners], axis=1)
    slots = np.nonzero(welded[:, 0] != welded[:, 1])[0]
    _, edge, count = np.unique(welded[slots], axis=0, return_inverse=True, return_counts=True)
    edge = edge.reshape(-1)
    face = slots // 3
    n_front = np.bincount(edge, weights=front[face], minlength=len(count))
    n_back = np.bincount(edge, weights=back[face], minlength=len(count))
    drawn = ((n_front > 0) & (n_back > 0)) | (count == 1)
    pick = np.empty(len(count), np.int64)
    pick[edge] = slots
    pick[edge[front[face]]] = slots[front[face]]  # the face toward the eye, where there is one
    chosen = pick[drawn]
    ends = p[corners[chosen]]  # (k, 2, 3)
    beside = np.repeat(normal[chosen // 3][:, None], 2, axis=1)
    return np.concatenate([ends, beside], axis=-1).reshape(-1, 6).astype(np.float32)


def _viewer(scene: ResolvedScene, node: Node) -> np.ndarray:
    v = scene.view
    if v.camera.projection == "orthographic":
        world = np.append(np.asarray(v.position, np.float64) - v.target, 0.0)
    else:
        world = np.append(np.asarray(v.position, np.float64), 1.0)
    return np.linalg.inv(node.matrix) @ world


def outline_uniforms(scene: ResolvedScene, node: Node, view: np.ndarray, proj: np.ndarray) -> dict:
    """Every uniform value a node's outline program may read (both stages share the names)."""
    o = node.outline
    model_view = view @ node.matrix
    return {
        "u_model": maths.gl_bytes(node.matrix),
        "u_normal_matrix": maths.gl_bytes(maths.normal_matrix(node.matrix)),
        "u_view_projection": maths.gl_bytes(proj @ view),
        "u_model_view": maths.gl_bytes(model_view),
        "u_normal_to_eye": maths.gl_bytes(maths.normal_matrix(model_view)),
        "u_projection": maths.gl_bytes(proj),
        "u_width": _f32(o.width),
        "u_viewport": _f32(scene.render.size),
        "u_color": _f32(o.color),
    }


def _release(plan: list[OutlineDraw]) -> None:
    for d in plan:
        for obj in d.owned:
            obj.release()


class OutlinePass:
    """Every hull and wireframe outline of a scene, planned once per scene like the forward pass."""

    def __init__(self, res) -> None:
        self.ctx, self.programs, self.meshes = res.ctx, res.programs, res.meshes
        self.plans = Plans(keep=1, release=_release)  # one scene at a time is enough here

    @staticmethod
    def wanted(scene: ResolvedScene) -> bool:
        return any(n.outline is not None for n in scene.nodes)

    def _draw(self, scene: ResolvedScene, node: Node, view: np.ndarray, proj: np.ndarray) -> OutlineDraw:
        o = node.outline
        stages = HULL_STAGES if o.method == "hull" else WIRE_STAGES
        program = self.programs.get(stages, outline_features(node))
        values = outline_uniforms(scene, node, view, proj)
        what = " + ".join(stages)
        uniforms = tuple(bind(program, values, OUTLINE_OPTIONAL, what, overridden(self.programs)))
        if o.method == "hull":
            vao = self.meshes.get(node.mesh, flat=False).hull_vao(program)
            return OutlineDraw(
                o.method, vao, uniforms, o.width, "cw" if maths.mirrors(node.matrix) else "ccw"
            )
        lines = wire_edges(node.mesh, _viewer(scene, node))
        if len(lines) == 0:
            return OutlineDraw(o.method, None, uniforms, o.width)
        ctx = self.meshes.ctx
        buffer = ctx.buffer(lines.tobytes())
        vao = ctx.vertex_array(program, [(buffer, "3f 3f", "a_position", "a_normal")])
        return OutlineDraw(o.method, vao, uniforms, o.width, owned=(vao, buffer))

    def plan(self, scene: ResolvedScene) -> list[OutlineDraw]:
        return self.plans.get(scene, self._build)

    def forget(self, keep: ResolvedScene | None = None) -> None:
        self.plans.forget(keep)

    def release(self) -> None:
        self.plans.forget()

    def _build(self, scene: ResolvedScene) -> list[OutlineDraw]:
        w, h = scene.render.size
        view, proj = scene.view.view_matrix(), scene.view.projection_matrix(w / h)
        return [self._draw(scene, n, view, proj) for n in scene.nodes if n.outline is not None]

    name = "outline"
    covers = False

    def drop_program(self, program) -> None:
        pass  # the plans hold the vertex arrays: forget() drops them

    def run(self, scene: ResolvedScene, target, outputs: dict) -> None:
        ctx = self.ctx
        target.color_only.use()  # the outline writes no geometry buffer
        for d in self.plan(scene):
            if d.vao is None:
                continue
            for uniform, data in d.uniforms:
                uniform.write(data)
            if d.method == "wireframe":
                ctx.enable_only(ctx.DEPTH_TEST)
                ctx.line_width = d.width
                ctx.depth_func = "<="
                d.vao.render(ctx.LINES)
                ctx.depth_func = "<"
            else:
                ctx.enable_only(ctx.DEPTH_TEST | ctx.CULL_FACE)
                ctx.cull_face, ctx.front_face = "front", d.front
                d.vao.render()
                ctx.cull_face, ctx.front_face = "back", "ccw"
