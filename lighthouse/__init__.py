"""lighthouse: YAML scenes rendered headless with the classic lighting models of the lecture.

The Python API, imported on first use so that the command line starts without it:
``render``, ``reference``, ``compare``, ``Session``, ``Image``, ``Sheet``, ``load`` (lighthouse/api.py);
``render_files``, ``Batch`` and ``output_paths`` (lighthouse/batches.py: a batch of files, as the
render command);
``render_sequence`` (lighthouse/api_sequence.py: one scene's frames, as render --frames);
``compare_files``, ``compare_part``, ``merge_sheet``, ``part_kind``, ``sheet_paths``
(lighthouse/api_sheets.py: the other sheets of compare and merge); ``bench``, ``Bench``,
``detail_table``, ``merge_bench`` (lighthouse/api_bench.py); ``watch`` (lighthouse/api_watch.py);
``key_table``, ``scene_schema``, ``write_schema``, ``shader_sources``, ``gpu_info``,
``check_spaces`` (lighthouse/api_inspect.py); ``allow_reading`` (lighthouse/api_access.py);
``write_examples``, ``example_files`` (lighthouse/examples.py: the example scenes); and
the errors. Each command of the command line is its options and one of these calls.
"""

__version__ = "0.1.0"
# The name on the package index (pip install lighthouse-shader): "lighthouse" there is another
# project's. The import package and the command stay lighthouse.
DISTRIBUTION = "lighthouse-shader"

_MODULES = {
    "api": ("Image", "Session", "Sheet", "compare", "load", "reference", "render"),
    "batches": ("Batch", "output_paths", "render_files"),
    "api_sequence": ("render_sequence",),
    "api_sheets": ("compare_files", "compare_part", "merge_sheet", "part_kind", "sheet_paths"),
    "api_bench": ("Bench", "bench", "detail_table", "merge_bench"),
    "api_watch": ("watch",),
    "api_inspect": (
        "SpaceCheck",
        "check_spaces",
        "gpu_info",
        "key_table",
        "scene_schema",
        "shader_sources",
        "write_schema",
    ),
    "api_access": ("allow_reading",),
    "examples": ("example_files", "write_examples"),
    "errors": (
        "LighthouseError",
        "SceneError",
        "ArgumentError",
        "ShaderError",
        "ContextError",
        "RenderError",
        "SceneWarning",
    ),
}
_HOME = {name: module for module, names in _MODULES.items() for name in names}
__all__ = [*_HOME, "__version__"]


def __getattr__(name: str):
    if name in _HOME:
        from importlib import import_module

        return getattr(import_module(f"lighthouse.{_HOME[name]}"), name)
    raise AttributeError(f"module 'lighthouse' has no attribute {name!r}")


def __dir__() -> list[str]:
    return sorted(__all__)
