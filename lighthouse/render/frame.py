"""A frame: the passes a scene needs, run in order into one float target, read back as an image."""

from __future__ import annotations

import numpy as np

from lighthouse.gpu.meshes import MeshBuffers
from lighthouse.gpu.programs import ProgramCache
from lighthouse.gpu.targets import TargetPool
from lighthouse.gpu.textures import TextureCache
from lighthouse.render.forward import ForwardPass
from lighthouse.scene.resolve import ResolvedScene


def background_rgba(background) -> tuple[float, float, float, float]:
    bg = list(background)
    return tuple(bg + [1.0]) if len(bg) == 3 else tuple(bg)


class Frame:
    """GPU state shared by every render of a run: programs, mesh buffers, targets."""

    def __init__(self, gpu, search=None) -> None:
        self.gpu = gpu
        self.ctx = gpu.ctx
        self.programs = ProgramCache(self.ctx, search, gpu.stats)
        self.meshes = MeshBuffers(self.ctx)
        self.targets = TargetPool(self.ctx)
        self.textures = TextureCache(self.ctx)
        self.forward = ForwardPass(self.programs, self.meshes, self.textures)

    def check_limits(self, scene: ResolvedScene) -> None:
        src, r = scene.file.source, scene.render
        limit = min(self.ctx.info["GL_MAX_RENDERBUFFER_SIZE"], self.ctx.info["GL_MAX_TEXTURE_SIZE"])
        if max(r.size) > limit:
            raise src.error(
                ("render", "size"), f"{r.size[0]}x{r.size[1]} exceeds this context's limit of {limit}"
            )
        if r.samples > max(1, self.ctx.max_samples):
            raise src.error(
                ("render", "samples"), f"{r.samples} exceeds this context's {self.ctx.max_samples}"
            )

    def prepare(self, scene: ResolvedScene) -> None:
        """Compile every program the scene needs (separately timed by the bench)."""
        self.check_limits(scene)
        self.gpu.use()
        self.forward.plan(scene)

    def render(self, scene: ResolvedScene) -> np.ndarray:
        """The scene as linear RGBA float32, (H, W, 4), row 0 at the top."""
        self.check_limits(scene)
        size, samples = tuple(scene.render.size), scene.render.samples
        self.gpu.use()  # another context (a second Session in this process) may be current
        target = self.targets.get(size, samples)
        target.fbo.use()
        self.ctx.viewport = (0, 0, *size)
        target.fbo.clear(*background_rgba(scene.render.background), depth=1.0)
        self.forward.run(self.ctx, scene)
        return target.read()

    def release(self) -> None:
        self.gpu.use()
        self.targets.release()
        self.textures.release()
        self.meshes.release()
        self.programs.release()
