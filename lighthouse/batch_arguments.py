"""render_files' arguments checked before any scene is read, each bad one an ArgumentError naming
it (the API's rule, lighthouse/api_arguments.py): a string for ``scenes`` iterated by character,
``format="jpg"`` was a KeyError, ``jobs=0`` and ``backend=5`` went on, ``output=5`` wrote 5.png."""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path
from typing import Any

from lighthouse import api_arguments as args
from lighthouse.errors import ArgumentError


def check_batch(scenes: Any, output, format, glsl, jobs, dask, backend, on_result, targets) -> list[Path]:
    """The scenes as paths, after every argument of render_files is checked."""
    from lighthouse.output.formats import NAMES

    items = args.items_of("scenes", scenes, "a list of scene files' paths")
    paths = [args.path_text("scenes", s, "scene files' paths (str or pathlib.Path)") for s in items]
    if output is not None:
        args.path_text("output", output)
    if format is not None and (not isinstance(format, str) or format.lower() not in NAMES):
        raise ArgumentError("format", f"{args.shown(format)} is not one of {', '.join(NAMES)}")
    if glsl is not None:
        args.folder("glsl", glsl)
    args.whole("jobs", jobs, "a whole number of worker processes", 1, 256)
    if dask is not None and not isinstance(dask, str):
        raise ArgumentError("dask", f"a scheduler's address or file (a str), not {args.shown(dask)}")
    args.backend(backend)
    if on_result is not None and not isinstance(on_result, Callable):
        raise ArgumentError("on_result", f"a function of one Outcome, not {args.shown(on_result)}")
    if targets is not None and len(args.items_of("targets", targets, "a list of targets")) != len(paths):
        raise ArgumentError("targets", "one target a scene")
    return paths
