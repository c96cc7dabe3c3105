"""A renderer: one context, one program cache and one mesh cache for every scene it renders (the
API's Session, lighthouse/api.py, wraps one)."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from lighthouse.frame.frame import Frame, FrameResult
from lighthouse.gpu.context import GpuContext, create_context
from lighthouse.scene import ResolvedScene, load_scene, resolve
from lighthouse.scene.resolve import Resources


class Renderer:
    """``search``: the GLSL roots (a --glsl folder over the built-in glsl/), None for the built-in
    alone; ``allow_read``: folders its scenes may read beyond their own and the working directory
    (lighthouse/scene/access.py)."""

    def __init__(
        self, backend: str | None = None, search: tuple[Path, ...] | None = None, allow_read=()
    ) -> None:
        from lighthouse.shaders import builtin_glsl_dir

        self.backend = backend
        self.search = search
        self.resources = Resources(allow_read, search or (builtin_glsl_dir(),))
        self._gpu: GpuContext | None = None
        self._frame: Frame | None = None

    @property
    def frame(self) -> Frame:
        """Made on first use, so that loading and validating scenes costs no context."""
        if self._frame is None:
            self._gpu = create_context(self.backend)
            self._frame = Frame(self._gpu, self.search)
        return self._frame

    @property
    def backend_name(self) -> str:
        """The context's backend (egl, osmesa), or "none" where nothing has been drawn yet."""
        return self._gpu.backend if self._gpu else "none"

    def gpu_info(self) -> dict:
        """The renderer's description, or placeholders where no context was made."""
        return self._gpu.info() if self._gpu else {"GL_RENDERER": "?", "backend": "?"}

    @property
    def stats(self) -> dict:
        return self._gpu.stats if self._gpu else {"programs_compiled": 0, "program_hits": 0}

    def load(self, path: str | Path, overrides=()) -> ResolvedScene:
        return resolve(load_scene(path, overrides), self.resources)

    def render(self, scene: ResolvedScene) -> np.ndarray:
        return self.draw(scene).image

    def draw(self, scene: ResolvedScene, **asked) -> FrameResult:
        """A render with what the caller asks for beside the image or in place of it (coverage,
        timing, encode: Frame.draw's keywords)."""
        return self.frame.draw(scene, **asked)

    def nothing_visible(self, scene: ResolvedScene) -> str | None:
        """After rendering ``scene``: why no object covered a pixel, in words, or None if one did."""
        if self.frame.covered is not False:
            return None
        from lighthouse.scene.framing import why_nothing_visible

        w, h = scene.render.size
        return f"{scene.file.path}: nothing is visible: {why_nothing_visible(scene.nodes, scene.view, w / h)}"

    def close(self) -> None:
        if self._frame is not None:
            self._frame.release()
            self._frame = None
        if self._gpu is not None:
            self._gpu.release()
            self._gpu = None

    def __enter__(self) -> Renderer:
        return self

    def __exit__(self, *exc) -> None:
        self.close()
