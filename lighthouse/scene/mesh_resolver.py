"""The resolver trimesh reads a mesh file's own files through (a glTF's buffers and images, an
OBJ's material libraries and textures): the scene's file-access policy again, so that whatever
mesh_checks.py did not foresee still cannot read outside the roots, block on a FIFO or read a
file past the mesh file bound."""

from __future__ import annotations

import os
from pathlib import Path

from trimesh.resolvers import FilePathResolver

from lighthouse import limits
from lighthouse.scene.access import ReadAccess, inside


class PolicyResolver(FilePathResolver):
    """trimesh's file resolver (names relative to the mesh file) held to ``access``'s roots."""

    def __init__(self, mesh_path: Path, access: ReadAccess) -> None:
        super().__init__(str(mesh_path))
        self.access = access

    def absolute(self, name: str) -> Path:
        path = Path(os.path.realpath(Path(self.parent) / name.strip()))
        if not inside(path, self.access.roots):
            raise ValueError(f"'{name}' is outside the folders this scene may read")
        return path

    def get(self, name: str) -> bytes:
        # trimesh's own order of candidates: as written, without a leading '/', the bare name.
        for candidate in dict.fromkeys((name.strip(), name.strip().lstrip("/"), os.path.split(name)[-1])):
            try:
                path = self.absolute(candidate)
                if path.is_file() and path.stat().st_size <= limits.MAX_MESH_FILE_BYTES:
                    return path.read_bytes()
            except (OSError, ValueError):
                continue
        raise FileNotFoundError(name)

    def namespaced(self, namespace: str) -> PolicyResolver:
        return PolicyResolver(Path(self.parent) / namespace / "_", self.access)

    def write(self, name: str, data) -> None:
        raise PermissionError("lighthouse never writes beside a mesh file")
