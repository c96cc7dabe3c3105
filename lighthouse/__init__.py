"""lighthouse: YAML scenes rendered headless with the classic lighting models of the lecture.

The Python API (lighthouse/api.py): ``render``, ``reference``, ``compare``, ``Session``, ``Image``,
``Sheet``, ``load``, ``render_files`` (lighthouse/batches.py: a batch of files, as the render
command) and the errors, imported on first use so that the command line starts without them.
"""

__version__ = "0.1.0"

_API = ("Image", "Session", "Sheet", "compare", "load", "reference", "render")
_BATCHES = ("Batch", "render_files")
_ERRORS = ("LighthouseError", "SceneError", "ArgumentError", "ShaderError", "ContextError", "RenderError")
__all__ = [*_API, *_BATCHES, *_ERRORS, "__version__"]


def __getattr__(name: str):
    if name in _API:
        from lighthouse import api

        return getattr(api, name)
    if name in _BATCHES:
        from lighthouse import batches

        return getattr(batches, name)
    if name in _ERRORS:
        from lighthouse import errors

        return getattr(errors, name)
    raise AttributeError(f"module 'lighthouse' has no attribute {name!r}")


def __dir__() -> list[str]:
    return sorted(__all__)
