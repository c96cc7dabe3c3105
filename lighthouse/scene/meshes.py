"""Mesh references (``mesh:`` of an object) to MeshData: primitives, or files read with trimesh."""

from __future__ import annotations

import difflib
import os
from pathlib import Path

import numpy as np

from lighthouse.errors import SceneError
from lighthouse.scene.geometry import MeshData
from lighthouse.scene.primitives import PRIMITIVES

MESH_SUFFIXES = (".obj", ".ply", ".stl", ".off", ".glb", ".gltf")


def is_file_mesh(name: str) -> bool:
    return name.lower().endswith(MESH_SUFFIXES)


def unknown_mesh_message(name: str) -> str:
    hint = difflib.get_close_matches(name, PRIMITIVES, n=1)
    tail = f" (did you mean '{hint[0]}'?)" if hint else ""
    return (
        f"unknown mesh '{name}': not one of {', '.join(PRIMITIVES)}, nor a mesh file "
        f"({', '.join(s[1:] for s in MESH_SUFFIXES)}){tail}"
    )


def shown(path: Path) -> str:
    """A path as the user would type it: relative to the working directory when inside it."""
    rel = os.path.relpath(path)
    return path.as_posix() if rel.startswith("..") else rel


def load_mesh_file(path: Path) -> MeshData:
    """Read a mesh file as one triangle mesh; raises SceneError (without location) on failure."""
    if not path.is_file():
        raise SceneError(f"mesh file not found: {shown(path)}")
    import trimesh  # heavy (about 0.4 s): only scenes with mesh files pay for it

    try:
        loaded = trimesh.load(str(path), force="mesh", process=True)
    except Exception as exc:  # trimesh raises many types for unreadable files
        raise SceneError(f"cannot read mesh file {shown(path)}: {exc}") from None
    faces = np.asarray(getattr(loaded, "faces", np.zeros((0, 3))))
    if len(faces) == 0:
        raise SceneError(f"mesh file {shown(path)} has no faces")
    v = np.asarray(loaded.vertices, dtype=np.float64)[faces]
    if not np.any(np.linalg.norm(np.cross(v[:, 1] - v[:, 0], v[:, 2] - v[:, 0]), axis=1) > 0):
        raise SceneError(f"mesh file {shown(path)} has no face of non-zero area")
    uv = getattr(getattr(loaded, "visual", None), "uv", None)
    uvs = None if uv is None or len(uv) != len(loaded.vertices) else np.asarray(uv)
    return MeshData.build(
        loaded.vertices, loaded.vertex_normals, faces, uvs, closed=bool(loaded.is_watertight)
    )


class MeshCache:
    """Each distinct (mesh, detail) built once per run; files re-read when their mtime changes."""

    def __init__(self) -> None:
        self._meshes: dict[tuple, MeshData] = {}

    def get(self, name: str, detail: int | None, base: Path) -> MeshData:
        if is_file_mesh(name):
            path = (base / name).resolve()
            try:
                stamp = path.stat().st_mtime_ns
            except OSError:
                stamp = None
            key = ("file", str(path), stamp)
            if key not in self._meshes:
                mesh = load_mesh_file(path)
                # One version per file: an edited file replaces its old mesh (long watch runs).
                for old in [k for k in self._meshes if k[:2] == key[:2]]:
                    del self._meshes[old]
                self._meshes[key] = mesh
            return self._meshes[key]
        prim = PRIMITIVES.get(name)
        if prim is None:
            raise SceneError(unknown_mesh_message(name))
        d = prim.default_detail if detail is None else detail
        if d > prim.max_detail:
            raise SceneError(
                f"detail {d} is too fine for {name} (at most {prim.max_detail}: {prim.detail_means})"
            )
        key = ("primitive", name, d)
        if key not in self._meshes:
            self._meshes[key] = prim.make(d)
        return self._meshes[key]
