"""What a scene depends on: the scene file, the files it references, and the GLSL files of its
programs (from the include graph the assembler recorded)."""

from __future__ import annotations

from pathlib import Path

from lighthouse.scene.meshes import is_file_mesh
from lighthouse.scene.model import Scene


def referenced_files(scene: Scene, base: Path) -> set[Path]:
    """Mesh files, albedo maps and ramp images named in the scene (as absolute paths)."""
    names: list[str] = []
    shadings = [scene.shading] + [o.shading for o in scene.objects]
    for obj in scene.objects:
        if obj.mesh is not None and is_file_mesh(obj.mesh):
            names.append(obj.mesh)
        if obj.material.albedo_map is not None:
            names.append(obj.material.albedo_map)
        names += [p.material.albedo_map for p in (obj.parts or {}).values() if p.material.albedo_map]
    names += [s.ramp.image for s in shadings if s.ramp.image is not None]
    files = {(base / n).resolve() for n in names}
    return files | {side.resolve() for f in files if is_file_mesh(f.name) for side in _sidecars(f)}


def _sidecars(path: Path) -> list[Path]:
    """What a mesh file names beside itself (a glTF's .bin and textures, an OBJ's .mtl and maps)."""
    from lighthouse.errors import SceneError
    from lighthouse.scene.mesh_checks import check_mesh_file

    try:
        return check_mesh_file(path, path.name).files if path.is_file() else []
    except (SceneError, OSError):
        return []  # what is missing or broken is the render's to report; the file itself is watched


def watch_roots(files: set[Path], dirs: set[Path]) -> set[Path]:
    """The folders to watch: each file's folder (so a file deleted and written again, as editors
    save, is still seen) and the GLSL folders, minus any inside another."""
    roots = {f.parent for f in files} | set(dirs)
    roots = {r for r in roots if r.exists()}
    return {r for r in roots if not any(o != r and o in r.parents for o in roots)}
