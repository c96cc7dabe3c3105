"""A frame: the passes a scene needs, run in order into one float target, read back as an image."""

from __future__ import annotations

import time

import numpy as np

from lighthouse.gpu import lights
from lighthouse.gpu.meshes import MeshBuffers
from lighthouse.gpu.programs import ProgramCache
from lighthouse.gpu.targets import TargetPool
from lighthouse.gpu.textures import TextureCache
from lighthouse.render.forward import ForwardPass
from lighthouse.scene.resolve import ResolvedScene


class Frame:
    """GPU state shared by every render of a run: programs, mesh buffers, targets."""

    def __init__(self, gpu, search=None) -> None:
        self.gpu = gpu
        self.search = search  # GLSL roots from the command line; a scene's shaders: folder otherwise
        self.ctx = gpu.ctx
        self.programs = ProgramCache(self.ctx, search, gpu.stats)
        self.meshes = MeshBuffers(self.ctx)
        self.targets = TargetPool(self.ctx)
        self.textures = TextureCache(self.ctx)
        self.forward = ForwardPass(self.programs, self.meshes, self.textures)
        self.passes_run: list[str] = []  # what the last render ran, in order
        self.coverage: np.ndarray | None = None  # the last render's coverage, (H, W) in [0, 1]
        self.keep_coverage = False  # set by whoever reads coverage
        self.time_gpu = False  # the bench: time the passes with a timer query (a sync per frame)
        self.last_gpu_ns: int | None = None
        self.last_draw_s: float | None = None  # the passes, synced with finish(), no readback
        self._timer = None
        self._covered_query = None
        self.covered: bool | None = None  # whether the last render's forward pass drew any sample
        self._outlines = self._post = None  # made when a scene first asks for them

    @property
    def outlines(self):
        if self._outlines is None:
            from lighthouse.render.outlines import OutlinePass

            self._outlines = OutlinePass(self.programs, self.meshes)
        return self._outlines

    @property
    def post(self):
        if self._post is None:
            from lighthouse.render.post import PostPass

            self._post = PostPass(self.ctx, self.programs)
        return self._post

    def _wants_outlines(self, scene: ResolvedScene) -> bool:
        return any(n.outline is not None for n in scene.nodes)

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
        counts = {t: sum(1 for li in scene.lights if li.type == t) for t in lights.TEXELS}
        need, room = lights.texels_needed(counts), lights.capacity(self.ctx)
        if need > room:  # the light texture: WIDTH texels a row, GL_MAX_TEXTURE_SIZE rows
            raise src.error(
                ("lights",),
                f"{len(scene.lights)} lights need {need} texels of the light texture, more than this "
                f"context's {room} ({lights.WIDTH} x GL_MAX_TEXTURE_SIZE {room // lights.WIDTH})",
            )

    def _use_roots(self, scene: ResolvedScene) -> None:
        from lighthouse.shaders import scene_glsl_dir, search_path

        if self.search is not None or scene.file.scene.shaders is None:  # --glsl wins over shaders:
            self.programs.search = self.search
            return
        self.programs.search = search_path(scene_glsl_dir(scene.file))

    def prepare(self, scene: ResolvedScene) -> None:
        """Compile every program the scene needs (separately timed by the bench)."""
        self.check_limits(scene)
        self.gpu.use()
        self._use_roots(scene)
        self.forward.plan(scene)
        if self._wants_outlines(scene):
            self.outlines.plan(scene)

    def render(self, scene: ResolvedScene) -> np.ndarray:
        """The scene as linear RGBA float32, (H, W, 4), row 0 at the top."""
        self.check_limits(scene)
        size, samples = tuple(scene.render.size), scene.render.samples
        self.gpu.use()  # another context (a second Session in this process) may be current
        self._use_roots(scene)
        target = self.targets.get(size, samples, gbuffer=scene.post_outline is not None)
        target.fbo.use()
        self.ctx.viewport = (0, 0, *size)
        background = scene.render.background_rgba()
        # Where coverage is wanted (the metrics), cleared with alpha 0 so that alpha is coverage, and
        # the background's alpha composited under it at the end; otherwise the clear gives the final
        # alpha directly (a resolved MSAA edge mixes to the same value), with no pass over the image.
        target.clear((*background[:3], 0.0 if self.keep_coverage else background[3]), scene.view.far)
        if self.time_gpu:
            if self._timer is None:
                self._timer = self.ctx.query(time=True)
            start = time.perf_counter()
            with self._timer:
                out = self._passes(scene, target)
                self.ctx.finish()  # so that the wall time below holds the rasterising too
            self.last_draw_s = time.perf_counter() - start
            # On llvmpipe the query misses most of the rasterising (done by worker threads at the
            # flush): the bench reports it beside the synced wall time, and charts the latter.
            self.last_gpu_ns = self._timer.elapsed
        else:
            out = self._passes(scene, target)
        if out is None:
            image = target.read()
        else:
            image = np.empty((size[1], size[0], 4), np.float32)
            out.read_into(image, components=4, dtype="f4")
            image = image[::-1]
        self.covered = bool(self._covered_query.samples)
        self.coverage = None
        if self.keep_coverage:
            alpha = image[..., 3]
            self.coverage = alpha.copy()
            alpha += background[3] * (1.0 - alpha)
        return image

    def shaders_changed(self, files) -> int:
        """A GLSL edit: recompile (on next use) only the programs that include a changed file."""
        self.gpu.use()
        dropped = self.programs.invalidate(set(files))
        for program in dropped:
            self.meshes.drop_program(program)
            if self._post is not None:
                self._post.drop_program(program)
        if dropped:
            self.forward.forget()
            if self._outlines is not None:
                self._outlines.forget()
        return len(dropped)

    def retain(self, scene: ResolvedScene) -> None:
        """Keep the GPU state ``scene`` uses, release the rest (long watch runs must not grow)."""
        self.gpu.use()
        self.forward.forget(keep=scene)
        if self._outlines is not None:
            self._outlines.forget(keep=scene)
        self.meshes.retain([n.mesh for n in scene.nodes])
        self.textures.retain(
            [n.albedo for n in scene.nodes if n.albedo is not None],
            [n.ramp for n in scene.nodes if n.ramp is not None],
        )

    def _passes(self, scene: ResolvedScene, target):
        """Run the passes the scene asks for; returns the framebuffer to read, or None for the target."""
        if self._covered_query is None:
            self._covered_query = self.ctx.query(samples=True)
        with self._covered_query:  # a nothing-visible image is a warning (render --strict: an error)
            self.forward.run(self.ctx, scene)
        self.passes_run = ["forward"]
        if self._wants_outlines(scene):
            target.color_only.use()
            self.outlines.run(self.ctx, scene)
            self.passes_run.append("outline")
        if scene.post_outline is None:
            return None
        self.passes_run.append(scene.post_outline.method)
        return self.post.run(scene, target)

    def release(self) -> None:
        self.gpu.use()
        if self._post is not None:
            self._post.release()
        if self._outlines is not None:
            self._outlines.release()
        self.targets.release()
        self.textures.release()
        self.meshes.release()
        self.programs.release()
