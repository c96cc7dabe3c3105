"""The expected failures, each with the exit status the CLI's one error boundary gives it."""

from __future__ import annotations


class LighthouseError(Exception):
    """A failure the user can act on: printed as one line, never as a traceback."""

    exit_code = 1


class SceneError(LighthouseError):
    """Bad input: a scene file, a --set override or a referenced file is wrong."""

    exit_code = 2


class ShaderError(LighthouseError):
    """A GLSL program failed to compile or link; the message names glsl/file:line."""


class ContextError(LighthouseError):
    """No headless OpenGL context could be made; the message names the packages to install."""


class RenderError(LighthouseError):
    """A render failed after the scene was accepted."""
