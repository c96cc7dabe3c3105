"""The one factory for the headless OpenGL context: EGL (through glcontext) or OSMesa."""

from __future__ import annotations

import os
from dataclasses import dataclass, field

from lighthouse.errors import ContextError

BACKENDS = ("auto", "egl", "osmesa")
PACKAGES = {"egl": "libegl1 libegl-mesa0 libgl1-mesa-dri", "osmesa": "libosmesa6"}


def _egl():
    import moderngl

    return moderngl.create_context(standalone=True, backend="egl", require=330)


def _osmesa():
    import moderngl

    from lighthouse.gpu.osmesa import OSMesaLoader

    moderngl.init_context(OSMesaLoader())
    ctx = moderngl.get_context()
    if ctx.version_code < 330:
        raise OSError(f"OpenGL {ctx.version_code} < 3.3")
    return ctx


@dataclass
class GpuContext:
    """A moderngl context and what made it; release it (or use ``with``) to free the driver's state."""

    ctx: object
    backend: str
    stats: dict = field(default_factory=lambda: {"programs_compiled": 0, "program_hits": 0})

    def info(self) -> dict[str, object]:
        i = self.ctx.info
        return {
            "backend": self.backend,
            "GL_RENDERER": i["GL_RENDERER"],
            "GL_VERSION": i["GL_VERSION"],
            "GL_VENDOR": i["GL_VENDOR"],
            "max_texture_size": i["GL_MAX_TEXTURE_SIZE"],
            "max_renderbuffer_size": i["GL_MAX_RENDERBUFFER_SIZE"],
            "max_samples": self.ctx.max_samples,
        }

    def use(self) -> None:
        """Make this context current, if it is not already.

        Never released back with __exit__: on llvmpipe each release and re-acquire costs about 2 ms
        a frame (a third of a 512x512 frame), so the context stays current until another is used.
        """
        if _CURRENT[0] is not self:
            if _BACKEND[0] not in (None, self.backend):
                # Another backend's context was made current since: EGL still thinks its own is
                # current and would skip the make-current that rebinds Mesa's dispatch (every
                # object creation then failed after an OSMesa session), so release it first.
                self.ctx.__exit__(None, None, None)
            self.ctx.__enter__()
            _CURRENT[0] = self
            _BACKEND[0] = self.backend

    def release(self) -> None:
        if self.ctx is not None:
            self.use()  # current while it is destroyed
            self.ctx.release()
            self.ctx = None
            _CURRENT[0] = None

    def __enter__(self) -> GpuContext:
        return self

    def __exit__(self, *exc) -> None:
        self.release()


_CURRENT: list[GpuContext | None] = [None]  # the context last made current in this process
_BACKEND: list[str | None] = [None]  # its backend


def create_context(backend: str | None = None) -> GpuContext:
    """``auto`` tries EGL, then OSMesa; a failure names both attempts and the packages to install."""
    backend = (backend or os.environ.get("LIGHTHOUSE_BACKEND") or "auto").lower()
    if backend not in BACKENDS:
        raise ContextError(f"unknown backend '{backend}': not one of {', '.join(BACKENDS)}")
    order = ("egl", "osmesa") if backend == "auto" else (backend,)
    makers = {"egl": _egl, "osmesa": _osmesa}
    failures = []
    for name in order:
        try:
            ctx = makers[name]()
        except Exception as exc:  # glcontext and ctypes raise assorted types; each is reported
            failures.append(
                f"{name}: {str(exc).strip().splitlines()[0] if str(exc).strip() else type(exc).__name__}"
            )
            continue
        gpu = GpuContext(ctx, name)
        _CURRENT[0], _BACKEND[0] = gpu, name  # a new context is current
        return gpu
    install = " or ".join(f"{PACKAGES[n]} ({n})" for n in order)
    raise ContextError(f"no headless OpenGL 3.3 context ({'; '.join(failures)}); install {install}")
