"""Post-processing outlines: edges found in images of the frame, composited over it.

sobel: a Sobel pass over the geometry buffer (eye normals and depth, written by the forward pass
as a second render target), dilation to the line width, composite.
canny: the whole pipeline as GPU passes: a scalar source image, a separable Gaussian blur, Sobel
gradient with non-maximum suppression and the double threshold, hysteresis repeated until an
occlusion query counts no change (or the iteration bound), dilation, composite.
Every pass is one full-screen triangle into a float texture; ``keep`` names the intermediate
images to read back (the tests compare them with SciPy and scikit-image).
"""

from __future__ import annotations

import math

import numpy as np

from lighthouse import maths
from lighthouse.frame.uniforms import POST_OPTIONAL, bind, overridden
from lighthouse.scene.model import CannyOutline, SobelOutline
from lighthouse.scene.resolve import ResolvedScene
from lighthouse.shaders.features import frame_gbuffer

FULLSCREEN = "fullscreen.vert"
HYSTERESIS_CHECK_EVERY = 4  # iterations between occlusion-query checks (each check is a sync)


def gaussian_weights(sigma: float) -> np.ndarray:
    """Centre-first one-sided weights, radius int(4 sigma + 0.5), as SciPy's gaussian_filter."""
    radius = max(int(4.0 * sigma + 0.5), 1)
    w = np.exp(-0.5 * (np.arange(radius + 1) / sigma) ** 2)
    return (w / (w[0] + 2.0 * w[1:].sum())).astype(np.float32)


def dilate_radius(width: float) -> int:
    return max(math.ceil((width - 1.0) / 2.0), 0)


class Images:
    """Float textures and framebuffers of one size, by name, reused across frames; another size
    replaces them (a batch of many sizes keeps one set)."""

    def __init__(self, ctx) -> None:
        self.ctx = ctx
        self._items: dict[tuple, tuple[object, object]] = {}

    def get(self, name: str, size: tuple[int, int]):
        key = (name, size)
        if key not in self._items:
            if any(k[1] != size for k in self._items):
                self.release()
            tex = self.ctx.texture(size, 4, dtype="f4")
            tex.filter = (self.ctx.NEAREST, self.ctx.NEAREST)
            tex.repeat_x = tex.repeat_y = False
            self._items[key] = (tex, self.ctx.framebuffer([tex]))
        return self._items[key]

    def release(self) -> None:
        for tex, fbo in self._items.values():
            fbo.release()
            tex.release()
        self._items.clear()


class PostPass:
    def __init__(self, res) -> None:
        self.ctx, self.programs = res.ctx, res.programs
        self.images = Images(res.ctx)
        self._vao = None
        self._query = None
        self.kept: dict[str, np.ndarray] = {}
        self.keep: set[str] = set()
        self.iterations = 0  # hysteresis passes run in the last frame
        # id(program) -> (program, every uniform name supplied to it): the handshake test reads it.
        self.supplied: dict[int, tuple[object, set[str]]] = {}

    def _program(self, frag: str, defines: dict | None = None):
        return self.programs.get((FULLSCREEN, frag), defines or {})

    def _draw(self, program, out: str, size, textures: dict[str, object], values: dict | None = None):
        """One full-screen pass of ``program`` into image ``out``, sampling ``textures``."""
        if self._vao is None:
            self._vao = {}
        vao = self._vao.get(id(program))
        if vao is None:
            vao = self._vao[id(program)] = self.ctx.vertex_array(program, [])
        samplers = {name: unit for unit, name in enumerate(textures)}
        supplied = {**samplers, **(values or {})}
        self.supplied.setdefault(id(program), (program, set()))[1].update(supplied)
        what = f"{FULLSCREEN} + post pass {out}"
        for uniform, value in bind(program, supplied, POST_OPTIONAL, what, overridden(self.programs)):
            uniform.value = value
        for name, tex in textures.items():
            if name in program:  # a source the defines left out is dropped by the compiler
                tex.use(samplers[name])
        tex, fbo = self.images.get(out, size)
        fbo.use()
        self.ctx.disable(self.ctx.DEPTH_TEST | self.ctx.CULL_FACE | self.ctx.BLEND)
        vao.render(vertices=3)
        if out in self.keep:
            self.kept[out] = self.read(out, size)
        return tex

    def read(self, name: str, size) -> np.ndarray:
        tex, _ = self.images.get(name, size)
        w, h = size
        return np.frombuffer(tex.read(), np.float32).reshape(h, w, 4)[::-1]

    name = "post"
    covers = False

    @staticmethod
    def wanted(scene: ResolvedScene) -> bool:
        return scene.post_outline is not None

    def plan(self, scene: ResolvedScene) -> None:
        pass  # its programs are made on first draw (their defines follow the outline's keys)

    def forget(self, keep: ResolvedScene | None = None) -> None:
        pass  # nothing per scene: images are per size, programs the cache's

    def run(self, scene: ResolvedScene, target, outputs: dict) -> None:
        """Edges of ``target`` (colour and geometry buffer) composited: the framebuffer the frame
        reads (outputs' IMAGE)."""
        from lighthouse.frame.passes import IMAGE

        o: SobelOutline | CannyOutline = scene.post_outline
        size = tuple(scene.render.size)
        w, h = size
        self._gbuffer = {"u_gbuffer": target.gbuffer_texture}  # read in the frame's layout
        if target.depth_texture is not None:
            self._gbuffer["u_depth"] = target.depth_texture
        self._layout = {frame_gbuffer(scene).macro: None}
        inverse = np.linalg.inv(scene.view.projection_matrix(w / h))
        column_major = np.frombuffer(maths.gl_bytes(inverse), np.float32).tolist()
        self._inverse = {"u_inverse_projection": tuple(column_major)}
        if "gbuffer" in self.keep and target.gbuffer_texture.dtype == "f4":  # the tests' forward frames
            self.kept["gbuffer"] = np.frombuffer(target.gbuffer_texture.read(), np.float32).reshape(h, w, 4)[
                ::-1
            ]
        if o.method == "sobel":
            edges = self._draw(
                self._program("post/sobel_edges.frag", self._layout),
                "sobel",
                size,
                self._gbuffer,
                {
                    "u_depth_threshold": o.depth_threshold,
                    "u_normal_threshold": o.normal_threshold,
                    **self._inverse,
                },
            )
            channel = 2
        else:
            edges = self._canny(o, size, target)
            channel = 0
        mask = self._draw(
            self._program(
                "post/dilate.frag",
                {"DILATE_RADIUS": str(dilate_radius(o.width)), "EDGE_CHANNEL": str(channel)},
            ),
            "mask",
            size,
            {"u_edges": edges},
        )
        self._draw(
            self._program("post/composite.frag"),
            "out",
            size,
            {"u_color": target.color_texture, "u_mask": mask},
            {"u_outline_color": tuple(o.color)},
        )
        outputs[IMAGE] = self.images.get("out", size)[1]

    def _canny(self, o: CannyOutline, size, target):
        source = f"CANNY_SOURCE_{o.source.upper()}"
        src = self._draw(
            self._program("post/canny_source.frag", {source: None, **self._layout}),
            "canny_source",
            size,
            {"u_color": target.color_texture, **self._gbuffer},
            self._inverse,
        )
        w = gaussian_weights(o.sigma)
        blur = self._program("post/blur.frag", {"KERNEL_RADIUS": str(len(w) - 1)})
        blur["u_weights"].write(w.tobytes())  # indexed: a missing name raises
        self.supplied.setdefault(id(blur), (blur, set()))[1].add("u_weights")
        half = self._draw(blur, "blur_x", size, {"u_image": src}, {"u_step": (1, 0)})
        smooth = self._draw(blur, "canny_blurred", size, {"u_image": half}, {"u_step": (0, 1)})
        state = self._draw(
            self._program("post/canny_nms.frag"),
            "canny_nms",
            size,
            {"u_image": smooth},
            {"u_low": o.low, "u_high": o.high},
        )
        return self._hysteresis(state, size, o.iterations)

    def _hysteresis(self, state, size, bound: int):
        step = self._program("post/canny_hysteresis.frag")
        changed = self._program("post/changed.frag")
        names = ("hyst_a", "hyst_b")
        current, self.iterations = state, 0
        if self._query is None:
            self._query = self.ctx.query(samples=True)
        while self.iterations < bound:
            previous = current
            current = self._draw(step, names[self.iterations % 2], size, {"u_state": previous})
            self.iterations += 1
            if self.iterations % HYSTERESIS_CHECK_EVERY == 0 or self.iterations == bound:
                with self._query:
                    self._draw(changed, "changed", size, {"u_a": previous, "u_b": current})
                if self._query.samples == 0:
                    break
        if "canny" in self.keep:
            self.kept["canny"] = np.frombuffer(current.read(), np.float32).reshape(size[1], size[0], 4)[::-1]
        return current

    def drop_program(self, program) -> None:
        self.supplied.pop(id(program), None)
        vao = (self._vao or {}).pop(id(program), None)
        if vao is not None:
            vao.release()

    def release(self) -> None:
        for vao in (self._vao or {}).values():
            vao.release()
        release_query = getattr(self._query, "release", None)
        if release_query is not None:
            release_query()
        self.images.release()
