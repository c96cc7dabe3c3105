"""The expected failures, each with the exit status the CLI's one error boundary gives it."""

from __future__ import annotations


class LighthouseError(Exception):
    """A failure the user can act on: printed as one line, never as a traceback."""

    exit_code = 1


class SceneError(LighthouseError):
    """Bad input: a scene file, a --set override or a referenced file is wrong. Where the error has
    a place, ``path`` (the scene file, or its name), ``line`` and ``col`` (1-based, None for a value
    from --set or a dict) and ``key`` (the key path, as ``objects[0].material.ks``) say where."""

    exit_code = 2

    def __init__(
        self,
        message: str,
        *,
        path: str | None = None,
        line: int | None = None,
        col: int | None = None,
        key: str | None = None,
    ) -> None:
        super().__init__(message)
        self.path, self.line, self.col, self.key = path, line, col, key


class ArgumentError(SceneError, TypeError, ValueError):
    """A bad argument of a Python API call (lighthouse/api.py), refused before any work starts: bad
    input (exit 2) whose message begins with the argument's name, also ``argument``; ``key`` is the
    key path inside it, where there is one (``set``'s ``camera.fov``, a dict scene's
    ``objects[0].scale``). It is also the TypeError or ValueError Python code expects of a bad
    argument, so ``except TypeError`` written against the API's first version still catches it."""

    def __init__(self, argument: str, problem: str, *, key: str | None = None) -> None:
        super().__init__(f"{argument}: {problem}", key=key)
        self.argument, self.problem = argument, problem

    def __reduce__(self):  # rebuilt from its own arguments: a worker process's error pickles
        return type(self), (self.argument, self.problem), {"key": self.key}


class ShaderError(LighthouseError):
    """A GLSL program failed to compile or link; the message names glsl/file:line."""


class ContextError(LighthouseError):
    """No headless OpenGL context could be made; the message names the packages to install."""


class SceneWarning(UserWarning):
    """A scene's warning in the Python API (the line the command line prints as ``warning: ...``):
    a key an override left out, a colour in 0-255 values, a view with nothing visible."""


class RenderError(LighthouseError):
    """A render failed after the scene was accepted."""


def internal_error(exc: BaseException, where: object | None = None) -> str:
    """The one line of a failure no stage expected (a bug), naming the scene it happened in."""
    from lighthouse.limits import cut

    text = " ".join(str(exc).split())  # one line, whatever the exception held
    place = f" in {where}" if where is not None else ""
    return f"internal error{place}: {type(exc).__name__}: {cut(text, 300)} (run with --traceback for details)"


def written_error(exc: OSError) -> str:
    """An output OSError in words: its reason and the file it names."""
    import errno

    name = f" ({exc.filename})" if getattr(exc, "filename", None) else ""
    if exc.errno in (errno.EEXIST, errno.ENOTDIR):  # mkdir or open through a file
        return f"a file is where a folder must be{name}"
    if exc.errno == errno.EISDIR:
        return f"a folder is where the file must be{name}"
    return f"{exc.strerror or exc}{name}"
