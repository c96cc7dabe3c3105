"""The forward pass: every object drawn once with its specialised program into the frame's target."""

from __future__ import annotations

import numpy as np

from lighthouse import maths
from lighthouse.render.space import light_uniforms, lighting_space
from lighthouse.scene.resolve import ResolvedScene
from lighthouse.shaders import FORWARD_STAGES, program_features


def _set(program, name: str, value) -> None:
    """Set a float uniform the program uses; the compiler drops unused ones, which is not an error."""
    if name in program:
        program[name].write(np.ascontiguousarray(value, dtype=np.float32).tobytes())


def _set_matrix(program, name: str, m: np.ndarray) -> None:
    if name in program:
        program[name].write(maths.gl_bytes(m))


class ForwardPass:
    def __init__(self, programs, meshes) -> None:
        self.programs = programs
        self.meshes = meshes

    def programs_for(self, scene: ResolvedScene) -> list[tuple]:
        """(node, features, program) for every node: compiles what the scene needs, once."""
        out = []
        for node in scene.nodes:
            f = program_features(scene, node)
            out.append((node, f, self.programs.get(FORWARD_STAGES, f.defines(), f.key)))
        return out

    def run(self, ctx, scene: ResolvedScene, size: tuple[int, int]) -> None:
        w, h = size
        view = scene.view.view_matrix()
        proj = scene.view.projection_matrix(w / h)
        eye_world = scene.view.position
        toward_viewer = maths.normalize(scene.view.position - scene.view.target)
        for node, features, program in self.programs_for(scene):
            space = lighting_space(scene, node, view)
            _set_matrix(program, "u_mvp", proj @ view @ node.matrix)
            _set_matrix(program, "u_to_space", space.model_to_space)
            _set_matrix(program, "u_normal_to_space", maths.normal_matrix(space.model_to_space))
            _set(program, "u_eye", space.point(eye_world))
            _set(program, "u_view_dir", space.direction(toward_viewer))
            _set(program, "u_length_to_world", space.length_to_world)
            m = node.material
            _set(program, "u_albedo", m.color)
            for name, value in (
                ("u_ka", m.ka),
                ("u_kd", m.kd),
                ("u_ks", m.ks),
                ("u_shininess", m.shininess),
                ("u_blinn_exponent", node.shading.blinn_exponent),
            ):
                _set(program, name, value)
            for name, value in light_uniforms(scene, space).items():
                _set(program, name, value)
            ctx.enable_only(
                ctx.DEPTH_TEST | (0 if features.two_sided or not node.mesh.closed else ctx.CULL_FACE)
            )
            gpu = self.meshes.get(node.mesh, flat=features.precision == "face")
            gpu.vao(program).render()
