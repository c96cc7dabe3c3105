"""Mesh references (``mesh:`` of an object): primitives as MeshData, files as their parts (mesh_files.py)."""

from __future__ import annotations

import difflib
import os
from collections import OrderedDict
from dataclasses import replace
from pathlib import Path

import numpy as np

from lighthouse import limits
from lighthouse.errors import SceneError
from lighthouse.scene.access import ReadAccess
from lighthouse.scene.geometry import MeshData, creased_normals, face_normals
from lighthouse.scene.mesh_files import MeshFile, load_mesh_file
from lighthouse.scene.primitives import PRIMITIVES
from lighthouse.scene.tangents import vertex_tangents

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


def _mended(mesh: MeshData, crease: float) -> MeshData:
    """A file's normals, with any zero one or one facing away from its face (both seen in real
    exports) replaced by the creased normal there; untouched when none is broken."""
    n = mesh.normals.astype(np.float64)
    unit = face_normals(mesh.positions, mesh.faces)
    good = (np.linalg.norm(n, axis=1)[mesh.faces] > 0.5) & (np.einsum("fkc,fc->fk", n[mesh.faces], unit) > 0)
    return mesh if good.all() else creased_normals(mesh, crease, keep_valid=True)


class NormalsError(SceneError):
    """``normals: file`` on a file without normals (located at the normals key, not the mesh)."""


def with_normals(mesh: MeshData, has_normals: bool, mode: str, crease: float) -> MeshData:
    """The shading normals ``normals:`` asks for: auto keeps a mesh's own (a file's or a
    primitive's) and creases a file without them at ``crease`` degrees; smooth and flat recompute
    (flat: every face its own normal; smooth: averaged across every edge); file keeps the file's."""
    if mode == "flat":
        return creased_normals(mesh, 0.0)
    if mode == "smooth":
        return creased_normals(mesh, 180.0)
    if has_normals:
        return _mended(mesh, crease)
    if mode == "file":
        raise NormalsError("has no normals of its own (normals: file); use auto, smooth or flat")
    return creased_normals(mesh, crease)


def _normal_mapped(part) -> bool:
    """A part whose normal map can be drawn: it has texture coordinates to read it at."""
    m = part.material
    return m is not None and part.mesh.uvs is not None and any(k == "normal" for k, _, _ in m.maps)


def _stamps(files) -> tuple:
    out = []
    for f in files:
        try:
            out.append(f.stat().st_mtime_ns)
        except OSError:
            out.append(None)
    return tuple(out)


class MeshCache:
    """Each distinct (mesh, detail, normals) built once per run; files re-read when their mtime changes."""

    def __init__(self, read: set[Path] | None = None) -> None:
        self._meshes: OrderedDict[tuple, MeshData] = OrderedDict()
        self._files: dict[tuple, MeshFile] = {}
        self._sidecars: dict[Path, tuple[Path, ...]] = {}  # each file's files read, as last loaded
        self.read = read if read is not None else set()  # every file asked for, found or not (watch)

    def file(self, name: str, access: ReadAccess, normals: str = "auto", crease: float = 30.0) -> MeshFile:
        """A mesh file's parts with the shading normals ``normals:`` asks for; the file and what
        it names are read only under ``access`` (lighthouse/scene/access.py)."""
        path = access.path(name, "mesh file")  # before anything looks at the file
        try:
            found = path.is_file()
        except (OSError, ValueError):
            found = False
        self.read.add(path)  # a missing file too: watch sees it appear
        if not found:
            raise SceneError(f"mesh file not found: {shown(path)}")
        # The stamp covers what the file brought in too: an edited .bin, .mtl or texture reloads it.
        stamp = _stamps(self._sidecars.get(path, (path,)))
        raw_key = ("file", str(path), stamp)
        if raw_key not in self._files:
            loaded = load_mesh_file(path, shown(path), access)
            # One version per file: an edited file replaces its old parts (long watch runs).
            for old in [k for k in self._files if k[1] == raw_key[1]]:
                del self._files[old]
            self._sidecars[path] = loaded.files
            raw_key = ("file", str(path), _stamps(loaded.files))
            self._files[raw_key] = loaded
        self.read.update(self._sidecars.get(path, ()))  # its .bin, .mtl and textures
        key = (*raw_key, normals, crease)
        if key not in self._files:
            loaded = self._files[raw_key]
            done: dict[int, MeshData] = {}  # parts that share a mesh keep sharing it
            try:
                mapped = {id(p.mesh) for p in loaded.parts if _normal_mapped(p)}
                for p in loaded.parts:
                    if id(p.mesh) not in done:
                        own = crease if p.crease is None else p.crease  # a glTF's: flat, by its spec
                        mesh = with_normals(p.mesh, p.has_normals, normals, own)
                        if id(p.mesh) in mapped and mesh.tangents is None:
                            mesh = vertex_tangents(mesh)  # the frame its normal map is drawn in
                        done[id(p.mesh)] = mesh
                parts = tuple(replace(p, mesh=done[id(p.mesh)]) for p in loaded.parts)
            except NormalsError as exc:
                raise NormalsError(f"mesh file {shown(path)} {exc}") from None
            self._files[key] = replace(loaded, parts=parts)
        return self._files[key]

    def get(self, name: str, detail: int | None, access: ReadAccess, normals: str = "auto") -> MeshData:
        """A primitive; ``normals`` flat or smooth recompute its normals, auto and file keep its own."""
        if is_file_mesh(name):
            return self.file(name, access, normals).parts[0].mesh
        if "." in name.lstrip("."):
            suffix = name[name.rindex(".") :]
            raise SceneError(
                f"unsupported mesh format '{suffix}' (mesh files: {', '.join(s[1:] for s in MESH_SUFFIXES)})"
            )
        prim = PRIMITIVES.get(name)
        if prim is None:
            raise SceneError(unknown_mesh_message(name))
        d = prim.default_detail if detail is None else detail
        if d > prim.max_detail:
            raise SceneError(
                f"detail {d} is too fine for {name} (at most {prim.max_detail}: {prim.detail_means})"
            )
        key = ("primitive", name, d, normals)
        if key not in self._meshes:
            built = prim.make(d)
            keep = normals in ("auto", "file")
            self._meshes[key] = built if keep else with_normals(built, True, normals, 0.0)
            self._bound(key)
        self._meshes.move_to_end(key)
        return self._meshes[key]

    def _bound(self, newest) -> None:
        """The least recently used primitives dropped past limits.MESH_CACHE_BYTES (a resolved
        scene keeps its own meshes: only the cache's reference goes)."""
        total = sum(m.nbytes for m in self._meshes.values())
        for key in list(self._meshes):
            if total <= limits.MESH_CACHE_BYTES or key == newest:
                break
            total -= self._meshes.pop(key).nbytes
