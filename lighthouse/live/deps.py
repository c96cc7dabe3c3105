"""The folders that watching a scene's files takes. What it depends on is recorded by what reads
it: the scene file, the files the mesh and image caches were asked for while resolving it
(``Resources.read``, missing ones too), and the GLSL files of its programs (the include graph the
assembler recorded); nothing here lists a scene's file-valued keys by hand."""

from __future__ import annotations

from pathlib import Path


def watch_folders(files: set[Path], user_dirs: set[Path]) -> set[Path]:
    """The folders to watch, each one alone (never recursively): each file's folder (so that a file
    deleted and written again, as editors save, is still seen), each user GLSL folder, and in it
    the folder where a new override of a GLSL file in use would appear (or, while that does not
    exist, the nearest one above it that does, where the missing folder's creation shows). A
    huge folder tree named as ``shaders:`` costs as many watches as the scene uses files."""
    from lighthouse.shaders import builtin_glsl_dir

    folders = {f.parent for f in files} | set(user_dirs)
    roots = (*user_dirs, builtin_glsl_dir())
    for f in files:
        for root in roots:
            if root not in f.parents:
                continue
            rel = f.parent.relative_to(root)
            for user in user_dirs:
                folder = user / rel
                while folder != user and not folder.is_dir():
                    folder = folder.parent
                folders.add(folder)
    return {d for d in folders if d.is_dir()}
