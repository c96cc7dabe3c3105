"""A mesh file read with trimesh as its parts: each node's triangles, its transform within the
file, and the material the file gives it (colour, texture, vertex colours).

Colour spaces follow each format's own rule: glTF's base colour factor and COLOR_0 are linear (the
glTF spec); an OBJ's ``Kd`` and the 8-bit vertex colours of PLY and OBJ are display (sRGB) values
and are decoded, as three.js's MTLLoader and PLYLoader do. Textures stay sRGB images (the GPU and
the albedo path decode them).
"""

from __future__ import annotations

import contextlib
import logging
from dataclasses import dataclass, replace
from pathlib import Path

import numpy as np

from lighthouse import limits
from lighthouse.errors import SceneError
from lighthouse.output.encode import srgb_to_linear
from lighthouse.scene.access import ReadAccess
from lighthouse.scene.geometry import MeshData, face_normals, is_closed, normalize_rows
from lighthouse.scene.mesh_checks import FileFacts, check_mesh_file
from lighthouse.scene.samplers import Sampler


@dataclass(frozen=True, eq=False)
class FileMaterial:
    """What the file says a part's surface is; None where it says nothing."""

    name: str | None
    color: tuple[float, float, float] | None  # linear RGB
    image: np.ndarray | None  # (H, W, 4) uint8 sRGB, row 0 at the top
    sampler: Sampler  # its texture's wrap and filters (scene/samplers.py; an OBJ's: the defaults)
    unused: tuple[str, ...] = ()  # features the lighting models cannot use (emissive, ...)
    metallic: float | None = None  # glTF's metallicFactor and roughnessFactor (the physical model's)
    roughness: float | None = None
    emissive: tuple[float, float, float] | None = None  # glTF's emissiveFactor x emissive strength
    alpha: float | None = None  # baseColorFactor[3]
    alpha_mode: str | None = None  # glTF's alphaMode in lower case: "opaque", "mask" or "blend"
    alpha_cutoff: float | None = None
    double_sided: bool | None = None  # glTF's doubleSided (false: back faces culled)
    maps: tuple[tuple[str, np.ndarray, Sampler], ...] = ()  # (material_maps kind, RGBA image, sampler)
    occlusion_strength: float = 1.0
    normal_scale: float = 1.0
    second_maps: tuple[str, ...] = ()  # the maps that read the mesh's second set (MeshData.uvs2)


@dataclass(frozen=True, eq=False)
class FilePart:
    name: str
    mesh: MeshData  # the file's normals where it has them (has_normals), else face-averaged
    has_normals: bool
    matrix: np.ndarray  # 4x4, the part's place in the file (node transforms composed)
    material: FileMaterial | None
    # The crease normals: auto gives it where the file has no normals; None: the object's
    # crease_angle (a glTF's are flat, 0: its spec asks for flat normals).
    crease: float | None = None


@dataclass(frozen=True, eq=False)
class MeshFile:
    path: Path
    parts: tuple[FilePart, ...]
    files: tuple[Path, ...]  # every file read: the mesh, buffers, material libraries, textures (and
    # those it names that are missing: their arrival reloads it)
    warnings: tuple[str, ...] = ()  # files it names that are missing, drawn without (unlocated)


@contextlib.contextmanager
def _quiet():
    """trimesh logs warnings and tracebacks (a missing optional package, an unreadable texture)
    through ``logging``; a successful load must print nothing, and failures are ours to word."""
    names = ["trimesh"] + [n for n in logging.Logger.manager.loggerDict if n.startswith("trimesh.")]
    loggers = [logging.getLogger(n) for n in names]  # a disabled parent does not stop its children
    old = [log.disabled for log in loggers]
    for log in loggers:
        log.disabled = True
    try:
        yield
    finally:
        for log, was in zip(loggers, old, strict=True):
            log.disabled = was


def _rgba(image) -> np.ndarray:
    a = np.ascontiguousarray(np.asarray(image.convert("RGBA"), dtype=np.uint8))
    a.setflags(write=False)
    return a


def _material(visual, facts: FileFacts) -> FileMaterial | None:
    """An OBJ's material (its Kd, 8-bit, and map_Kd) as trimesh read it."""
    m = getattr(visual, "material", None)
    if m is None:
        return None
    name = getattr(m, "name", None)
    if facts.library_missing and name not in facts.defined:
        return None  # trimesh's stand-in (grey, a 2x2 texture) for a material it never read
    diffuse = getattr(m, "diffuse", None)  # SimpleMaterial (OBJ's Kd, 8-bit)
    color = None if diffuse is None else tuple(srgb_to_linear(np.asarray(diffuse)[:3] / 255).tolist())
    # The texture is read here, held to the pixel budget before it is decoded: trimesh opens it
    # lazily (a header claiming 9000 x 9000 pixels, or cut short, failed only when converted).
    if name in facts.textures:
        from lighthouse.scene.images import open_image

        try:
            with open_image(facts.textures[name], facts.textures[name].name) as im:
                return FileMaterial(name, color, _rgba(im), Sampler())
        except SceneError as exc:
            if "over the limit" in str(exc):
                raise SceneError(f"mesh file {facts.shown}: {exc}") from None
            raise SceneError(
                f"mesh file {facts.shown}: the texture '{facts.textures[name].name}' (material '{name}') "
                "is not a readable image"
            ) from None
        except OSError:
            raise SceneError(
                f"mesh file {facts.shown}: the texture '{facts.textures[name].name}' (material '{name}') "
                "is not a readable image"
            ) from None
    image = getattr(m, "image", None)
    if image is not None:  # one trimesh found itself (a PLY's "comment TextureFile"), opened lazily
        problem = limits.pixels_problem(*image.size)
        whose = f"mesh file {facts.shown}: the texture of material '{name}'"
        if problem:
            raise SceneError(f"{whose} is too large: {problem}")
        try:
            image = _rgba(image)
        except (OSError, ValueError, SyntaxError):
            raise SceneError(f"{whose} is not a readable image") from None
    return FileMaterial(name, color, image, Sampler())


def _part(name: str, geom, facts: FileFacts) -> FilePart | None:
    """A part of an OBJ, PLY, STL or OFF file, as trimesh read it."""
    faces = np.asarray(getattr(geom, "faces", np.zeros((0, 3))), dtype=np.int64).reshape(-1, 3)
    if len(faces) == 0:
        return None
    positions = np.asarray(geom.vertices, dtype=np.float64)
    # What the file's own checks could not see (a glTF's indices in a .bin beside it): before any
    # indexing with them, whatever the format.
    if faces.min() < 0 or faces.max() >= len(positions):
        k = int(faces.max() if faces.max() >= len(positions) else faces.min())
        raise SceneError(f"mesh file {facts.shown}: a face names vertex {k}, and it has {len(positions)}")
    visual = getattr(geom, "visual", None)
    kind = getattr(visual, "kind", None)
    uv = getattr(visual, "uv", None)
    uvs = None if uv is None or len(uv) != len(positions) else np.asarray(uv, dtype=np.float64)
    colors = None
    if kind == "vertex":
        colors = np.asarray(visual.vertex_colors, dtype=np.float64)[:, :3] / 255
    elif kind == "face":  # one colour per face: every corner its own vertex
        colors = np.repeat(np.asarray(visual.face_colors, dtype=np.float64)[:, :3] / 255, 3, axis=0)
        positions, uvs = positions[faces].reshape(-1, 3), None if uvs is None else uvs[faces].reshape(-1, 2)
        faces = np.arange(faces.size).reshape(-1, 3)
    if colors is not None:  # 8-bit display values (PLY's and OBJ's vertex colours)
        colors = srgb_to_linear(colors)
    # trimesh keeps the normals a file gave in its cache; reading vertex_normals otherwise computes them.
    has_normals = "vertex_normals" in geom._cache and kind != "face"
    normals = np.asarray(geom.vertex_normals, dtype=np.float64) if has_normals else None
    mesh = _mesh(positions, normals, faces, uvs, colors)
    material = _material(visual, facts) if kind not in ("vertex", "face") else None
    return FilePart(name, mesh, has_normals, np.eye(4), material)


def _mesh(positions, normals, faces, uvs, colors, tangents=None, uvs2=None) -> MeshData:
    if normals is None:
        normals = np.zeros_like(positions)
        np.add.at(normals, faces, face_normals(positions, faces)[:, None, :])
        normals = normalize_rows(normals)  # a stand-in: normals: auto creases them (meshes.py)
    closed = is_closed(positions, faces)
    return MeshData.build(positions, normals, faces, uvs, closed, colors, tangents, uvs2)


def _gltf_parts(facts: FileFacts) -> list[FilePart]:
    """Each primitive of the scene's nodes (gltf_read.py), with its material by index; nodes
    sharing a mesh share its arrays (and GPU buffers)."""
    from lighthouse.scene import gltf_read
    from lighthouse.scene.gltf_nodes import world_matrices

    f = facts.gltf
    doc = f.doc
    images: dict[int, np.ndarray | None] = {}
    meshes: dict[tuple[int, int], MeshData] = {}
    parts = []
    for p in gltf_read.primitives(f, world_matrices(doc, facts.shown)):
        m = gltf_read.material(doc, p.material)
        image, sampler = None, Sampler()
        if m.texture is not None:
            k, sampler = m.texture
            if k not in images:
                images[k] = f.image(k, f"its texture '{gltf_read.image_name(doc, k)}'")
            image = images[k]
        maps = []
        for kind, k, map_sampler in m.maps:
            if k not in images:
                images[k] = f.image(k, f"its texture '{gltf_read.image_name(doc, k)}'")
            if images[k] is not None:
                maps.append((kind, images[k], map_sampler))
        if p.key not in meshes:
            meshes[p.key] = _mesh(p.positions, p.normals, p.faces, p.uvs, p.colors, p.tangents, p.uvs2)
        material = FileMaterial(
            m.name, m.color, image, sampler, m.unused, m.metallic, m.roughness, m.emissive, *m.alpha,
            m.double_sided, tuple(maps), m.occlusion_strength, m.normal_scale, m.second_maps,
        )  # fmt: skip
        crease = None if p.normals is not None else 0.0
        parts.append(FilePart(p.label, meshes[p.key], p.normals is not None, p.matrix, material, crease))
    facts.missing.extend(f.warnings)
    if f.skipped and parts:  # said once, on the first part: --explain lists what is not drawn
        first = parts[0]
        said = f"points and lines ({f.skipped} primitive{'s' if f.skipped > 1 else ''})"
        unused = (*(first.material.unused if first.material else ()), said)
        parts[0] = replace(first, material=replace(first.material, unused=unused))
    return parts


def _named(parts: list[FilePart]) -> list[FilePart]:
    """Parts named for --set and explain, numbered where a name repeats (name, name_2, ...)."""
    out, seen, tried = [], set(), {}
    for part in parts:
        # Numbering goes on from the last number this name took (from 2 each time was quadratic
        # where many parts share a name; name_2 ... name_k-1 are all taken either way).
        unique, k = part.name, tried.get(part.name, 2)
        while unique in seen:
            unique, k = f"{part.name}_{k}", k + 1
        seen.add(unique)
        tried[part.name] = k
        out.append(replace(part, name=unique))
    return out


def _trimesh_parts(path: Path, facts: FileFacts, access: ReadAccess) -> list[FilePart]:
    """An OBJ's groups (or the one part of a PLY, STL or OFF: named by the file's stem)."""
    import trimesh  # heavy (about 0.4 s): only scenes with such files pay for it

    from lighthouse.scene.mesh_resolver import PolicyResolver

    with _quiet():
        try:
            scene = trimesh.load_scene(str(path), process=False, resolver=PolicyResolver(path, access))
        except Exception:  # trimesh raises many types for unreadable files; none of it is for the user
            fmt = path.suffix[1:].upper()
            raise SceneError(
                f"mesh file {facts.shown} is not a readable {fmt} file (truncated or corrupt)"
            ) from None
        found = []
        # These formats have no node transforms: trimesh places each geometry once, at the
        # identity, so each part keeps _part's identity matrix.
        for node in scene.graph.nodes_geometry:
            _, geom_name = scene.graph[node]
            part = _part(geom_name, scene.geometry[geom_name], facts)
            if part is not None:
                found.append(part)
    if len(found) == 1:
        return [replace(found[0], name=path.stem)]
    return found


def load_mesh_file(path: Path, shown: str, access: ReadAccess) -> MeshFile:
    """Read a mesh file's parts, and what it names only under ``access``; raises SceneError
    (without location) on failure."""
    limits.check_regular_file(path, "mesh file", limits.MAX_MESH_FILE_BYTES)
    facts = check_mesh_file(path, shown, access)
    found = _gltf_parts(facts) if facts.gltf is not None else _trimesh_parts(path, facts, access)
    if not found:
        raise SceneError(f"mesh file {shown} has no faces")
    parts = _named(found)
    for p in parts:  # the GPU reads them as float32: beyond its range they would draw as nothing
        if not np.all(np.abs(p.mesh.positions) <= limits.FLOAT32_MAX):
            raise SceneError(f"mesh file {shown} has vertex coordinates beyond float32's finite range")
    areas = [np.linalg.norm(face_normals(p.mesh.positions, p.mesh.faces), axis=1) for p in parts]
    if not any(np.any(a > 0) for a in areas):
        raise SceneError(f"mesh file {shown} has no face of non-zero area")
    return MeshFile(path, tuple(parts), (path, *facts.files), tuple(facts.missing))
