"""The example scenes, shipped in the wheel (lighthouse/examples/, from the repository's scenes/),
written out with everything they reference (meshes, textures, ramps, GLSL) by
``lighthouse examples DIR`` so that a plain install can render them: ``lighthouse render
DIR/*.yaml -o out/``."""

from __future__ import annotations

import shutil
from pathlib import Path

from lighthouse.errors import ArgumentError, SceneError


def examples_dir() -> Path:
    """The shipped examples: inside the package when installed, else the repository's scenes/."""
    here = Path(__file__).resolve().parent
    packaged = here / "examples"
    return packaged if packaged.is_dir() else here.parent / "scenes"


def example_files() -> list[Path]:
    """Every file of the examples, relative to their folder, in order (no caches, no hidden files)."""
    root = examples_dir()
    return sorted(
        p.relative_to(root)
        for p in root.rglob("*")
        if p.is_file() and not any(part.startswith((".", "__")) for part in p.relative_to(root).parts)
    )


def write_examples(folder: str | Path = "examples", *, overwrite: bool = False) -> list[Path]:
    """Copy the example scenes and their files into ``folder`` (made if missing) and return the
    written paths. A file already there is an error naming it, before anything is written, unless
    ``overwrite``; each file is written whole or not at all (a temporary file renamed)."""
    from lighthouse.output.atomic import atomic_path

    if not isinstance(folder, (str, Path)):
        raise ArgumentError("folder", f"must be a path (a str or Path), not {type(folder).__name__}")
    out = Path(folder)
    if out.exists() and not out.is_dir():
        raise SceneError(f"{out}: exists and is not a folder: give a folder for the examples")
    root, files = examples_dir(), example_files()
    if not overwrite:
        there = [out / f for f in files if (out / f).exists() or (out / f).is_symlink()]
        if there:
            more = f" (and {len(there) - 1} more)" if len(there) > 1 else ""
            raise SceneError(f"{there[0]}: exists{more}: give an empty folder, or --force to replace them")
    written = []
    for rel in files:
        target = out / rel
        with atomic_path(target) as tmp:
            shutil.copyfile(root / rel, tmp)
        written.append(target)
    return written
