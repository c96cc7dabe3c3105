"""A frame: the passes a scene needs, run in order into one float target, read back as an image.

Every pass has one interface (frame/passes.py's Pass) and is built from one PassResources, the
list from the pass table alone; what a pass makes for another is published in the draw's outputs.
``Frame.passes_for(scene)`` is the list render and ``--explain`` both use; the 8-bit encoding is a
readback of the frame's result, on the caller's request. A
render's result (image, coverage, timings, the passes run) belongs to that call (FrameResult),
asked for by its caller, not read from flags on the shared frame.
"""

from __future__ import annotations

import time
from dataclasses import dataclass

import numpy as np

from lighthouse.frame.encode import EncodePass
from lighthouse.frame.passes import IMAGE, PassResources, pass_label, pass_types
from lighthouse.frame.plans import Plans
from lighthouse.gpu import lights
from lighthouse.gpu.meshes import MeshBuffers
from lighthouse.gpu.programs import ProgramCache
from lighthouse.gpu.targets import TargetPool
from lighthouse.gpu.textures import TextureCache
from lighthouse.scene.resolve import ResolvedScene
from lighthouse.shaders.features import frame_gbuffer


@dataclass(frozen=True, eq=False)
class FrameResult:
    """One render: the image (linear RGBA float32, (H, W, 4), row 0 at the top) and what the caller
    asked for with it."""

    image: np.ndarray | None  # None where the caller asked for the 8-bit encoding alone
    passes: tuple[str, ...]  # what ran, in order
    covered: bool  # whether an object drew any sample (else: nothing visible)
    coverage: np.ndarray | None = None  # (H, W) in [0, 1], with coverage=True
    draw_s: float | None = None  # the passes, synced with finish(), no readback (timing=True)
    gpu_ns: int | None = None  # the timer query's (timing=True); misses llvmpipe's threads
    pixels: np.ndarray | None = None  # (H, W, 3 or 4) uint8, top-down, with encode=(encoding, alpha)
    finite: bool = True  # whether every pixel was finite (known on the GPU path; else the writer checks)


class Frame:
    """GPU state shared by every render of a run: programs, mesh buffers, targets, the passes."""

    def __init__(self, gpu, search=None) -> None:
        self.gpu = gpu
        self.search = search  # GLSL roots from the command line; a scene's shaders: folder otherwise
        self.ctx = gpu.ctx
        self.programs = ProgramCache(self.ctx, search, gpu.stats)
        self.meshes = MeshBuffers(self.ctx)
        self.targets = TargetPool(self.ctx)
        self.textures = TextureCache(self.ctx)
        res = PassResources(self.ctx, self.programs, self.meshes, self.textures)
        self.passes = tuple(t(res) for t in pass_types())  # in the order they run
        self.named = {p.name: p for p in self.passes}  # the bench and the tests reach one by name
        self.encoder = EncodePass(res)  # a readback of the result, not a scene's pass
        self.last: FrameResult | None = None  # the latest render's (Renderer.nothing_visible reads it)
        self._timer = None
        self._covered_query = None
        self._uniforms_checked = Plans(16)  # the scenes whose uniforms were checked

    # The latest render's, for callers that render through Renderer.render and ask afterwards.
    @property
    def coverage(self) -> np.ndarray | None:
        return None if self.last is None else self.last.coverage

    @property
    def covered(self) -> bool | None:
        return None if self.last is None else self.last.covered

    @property
    def passes_run(self) -> list[str]:
        return [] if self.last is None else list(self.last.passes)

    def passes_for(self, scene: ResolvedScene) -> list:
        return [p for p in self.passes if p.wanted(scene)]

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
        need, room = lights.texels_needed(scene.light_counts), lights.capacity(self.ctx)
        if need > room:  # the light texture: WIDTH texels a row, GL_MAX_TEXTURE_SIZE rows
            raise src.error(
                ("lights",),
                f"{len(scene.lights)} lights need {need} texels of the light texture, more than this "
                f"context's {room} ({lights.WIDTH} x GL_MAX_TEXTURE_SIZE {room // lights.WIDTH})",
            )

    def _use_roots(self, scene: ResolvedScene) -> None:
        # --glsl (the session's search) wins over the scene's shaders: folder.
        self.programs.search = self.search if self.search is not None else scene.glsl_roots

    def check_uniforms(self, scene: ResolvedScene) -> None:
        """The scene's uniforms: against the user GLSL of its programs (frame/user_uniforms.py),
        once per scene: from the programs' source text, before anything is compiled."""
        from lighthouse.frame import user_uniforms
        from lighthouse.shaders import assemble, scene_programs

        def build(scene: ResolvedScene) -> list:
            given = scene.uniforms or any(n.uniforms for n in scene.nodes)
            if not given and self.programs.search is None and not any(n.model_file for n in scene.nodes):
                return []  # no user GLSL and no uniforms: nothing to check
            sources: dict[str, list] = {}
            for _, stages, defines, users, model in scene_programs(scene):
                assembled = [assemble(stage, defines, self.programs.search, model) for stage in stages]
                for user in users:
                    sources.setdefault(user, []).extend(assembled)
            user_uniforms.check(scene, sources)
            return []

        self._uniforms_checked.get(scene, build)

    def prepare(self, scene: ResolvedScene) -> None:
        """Compile every program the scene needs (separately timed by the bench)."""
        self.check_limits(scene)
        self.gpu.use()
        self._use_roots(scene)
        self.check_uniforms(scene)
        for p in self.passes_for(scene):
            p.plan(scene)

    def render(self, scene: ResolvedScene) -> np.ndarray:
        """The scene as linear RGBA float32, (H, W, 4), row 0 at the top."""
        return self.draw(scene).image

    def draw(
        self,
        scene: ResolvedScene,
        *,
        coverage: bool = False,
        timing: bool = False,
        encode: tuple[str, bool] | None = None,
    ) -> FrameResult:
        """Render ``scene``; ``coverage``: with each pixel's coverage (alpha before the background's
        is composited under it); ``timing``: the passes timed (a sync per frame, for the bench);
        ``encode`` = (encoding, alpha): the 8-bit pixels a PNG holds, encoded on the GPU
        (frame/encode.py), in place of the float image."""
        if encode is not None and coverage:
            raise ValueError("coverage needs the float image: ask for it or for the 8-bit encoding")
        self.check_limits(scene)
        size, samples = tuple(scene.render.size), scene.render.samples
        self.gpu.use()  # another context (a second Renderer in this process) may be current
        self._use_roots(scene)
        self.check_uniforms(scene)
        target = self.targets.get(size, samples, frame_gbuffer(scene), deferred=bool(scene.screen_lit))
        target.fbo.use()
        self.ctx.viewport = (0, 0, *size)
        background = scene.render.background_rgba()
        # Where coverage is wanted (the metrics), cleared with alpha 0 so that alpha is coverage, and
        # the background's alpha composited under it at the end; otherwise the clear gives the final
        # alpha directly (a resolved MSAA edge mixes to the same value), with no pass over the image.
        target.clear((*background[:3], 0.0 if coverage else background[3]), scene.view.far)
        draw_s = gpu_ns = None
        if timing:
            if self._timer is None:
                self._timer = self.ctx.query(time=True)
            start = time.perf_counter()
            with self._timer:
                out, ran = self._passes(scene, target)
                self.ctx.finish()  # so that the wall time below holds the rasterising too
            draw_s = time.perf_counter() - start
            # On llvmpipe the query misses most of the rasterising (done by worker threads at the
            # flush): the bench reports it beside the synced wall time, and charts the latter.
            gpu_ns = self._timer.elapsed
        else:
            out, ran = self._passes(scene, target)
        if encode is not None:
            if out is None:
                target.resolve()
            source = target.color_texture if out is None else out.color_attachments[0]
            pixels, finite = self.encoder.run(source, size, *encode)
            self.last = FrameResult(
                None,
                (*ran, "encode"),
                bool(self._covered_query.samples),
                None,
                draw_s,
                gpu_ns,
                pixels,
                finite,
            )
            self._bound(scene)
            return self.last
        if out is None:
            image = target.read()
        else:
            image = np.empty((size[1], size[0], 4), np.float32)
            out.read_into(image, components=4, dtype="f4")
            image = image[::-1]
        covered = None
        if coverage:
            alpha = image[..., 3]
            covered = alpha.copy()
            alpha += background[3] * (1.0 - alpha)
        self.last = FrameResult(image, tuple(ran), bool(self._covered_query.samples), covered, draw_s, gpu_ns)
        self._bound(scene)
        return self.last

    def _bound(self, scene: ResolvedScene) -> None:
        """After a draw (no plan in use): past a cache's budget (limits.py), forget every pass's
        plans (they hold vertex arrays and programs) and evict the least recently used programs,
        mesh buffers and textures, never the scene just drawn's meshes and textures."""
        from lighthouse import limits

        over = (
            len(self.programs) > limits.PROGRAMS_KEPT
            or self.meshes.bytes > limits.GPU_MESH_BYTES
            or self.textures.bytes > limits.TEXTURE_BYTES
        )
        if not over:
            return
        for p in self.passes:
            p.forget()
        self._drop_programs(self.programs.evict(limits.PROGRAMS_KEPT))
        self.meshes.evict(limits.GPU_MESH_BYTES, [n.mesh for n in scene.nodes])
        self.textures.evict(
            limits.TEXTURE_BYTES,
            _images(scene),
            [n.ramp for n in scene.nodes if n.ramp is not None],
        )

    def _drop_programs(self, dropped) -> None:
        for program in dropped:
            self.meshes.drop_program(program)
            for p in self.passes:
                p.drop_program(program)
            self.encoder.drop_program(program)

    def _passes(self, scene: ResolvedScene, target):
        """Run the scene's passes; returns (the framebuffer to read, or None for the target's colour,
        and the passes' names)."""
        if self._covered_query is None:
            self._covered_query = self.ctx.query(samples=True)
        wanted = self.passes_for(scene)
        last_cover = max((k for k, p in enumerate(wanted) if p.covers), default=-1)
        outputs: dict = {}  # what the passes publish for each other and for the frame (passes.py)
        ran = []

        def run(p) -> None:
            p.run(scene, target, outputs)
            ran.append(pass_label(p, scene))

        # The query counts the samples the objects' passes draw: a nothing-visible image is a
        # warning (render --strict: an error).
        with self._covered_query:
            for p in wanted[: last_cover + 1]:
                run(p)
        for p in wanted[last_cover + 1 :]:
            run(p)
        return outputs.get(IMAGE), ran

    def shaders_changed(self, files) -> int:
        """A GLSL edit: recompile (on next use) only the programs that include a changed file."""
        self.gpu.use()
        dropped = self.programs.invalidate(set(files))
        self._drop_programs(dropped)
        if dropped:
            for p in self.passes:
                p.forget()
        return len(dropped)

    def retain(self, scene: ResolvedScene) -> None:
        """Keep the GPU state ``scene`` uses, release the rest (long watch runs must not grow)."""
        self.gpu.use()
        for p in self.passes:
            p.forget(keep=scene)
        self.meshes.retain([n.mesh for n in scene.nodes])
        self.textures.retain(
            _images(scene),
            [n.ramp for n in scene.nodes if n.ramp is not None],
            _ltc_lobes(scene),
        )

    def release(self) -> None:
        self.gpu.use()
        self.encoder.release()
        for p in reversed(self.passes):
            p.release()
        self.targets.release()
        self.textures.release()
        self.meshes.release()
        self.programs.release()


def _ltc_lobes(scene: ResolvedScene) -> set[str]:
    """The fitted tables ``scene``'s programs read (area_method: ltc under area lights)."""
    from lighthouse.scene import area_methods
    from lighthouse.shaders import program_set

    lobes = set()
    for node in scene.nodes:
        f = program_set(scene).of(node)
        if f.area_method is not None and area_methods.TABLE[f.area_method].table:
            lobes.add(f.ltc_lobe)
    return lobes


def _images(scene: ResolvedScene) -> list:
    """The images ``scene`` samples: albedo maps, a mesh file's other maps and its uniforms'
    sampler2D images (a texture not listed here is released by retain, under a kept plan)."""
    from lighthouse.frame.user_uniforms import images

    maps = [image for n in scene.nodes for _, image, _ in n.maps]
    return [n.albedo for n in scene.nodes if n.albedo is not None] + maps + images(scene)
