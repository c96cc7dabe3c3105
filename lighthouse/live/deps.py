"""What a scene depends on: the scene file, the files it references, and the GLSL files of its
programs (from the include graph the assembler recorded); and the folders that watching them
takes."""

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
