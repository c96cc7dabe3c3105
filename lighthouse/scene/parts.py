"""A mesh file's parts as the scene's drawable nodes: each part's world matrix (the file's node
transform under the object's), and its material by one explicit rule of precedence, per key:

1. what the scene writes for the part (``objects[i].parts.<part>.material.<key>``);
2. what the scene writes for the object (``objects[i].material.<key>``);
3. what the file says (glTF base colour factor and texture with its sampler's wrap, OBJ ``Kd`` and
   ``map_Kd``; white under vertex colours, which always multiply the colour);
4. the default of ``Material``.

"Written" is read from the scene's source marks, so a key set to its default value still wins.
"""

from __future__ import annotations

from dataclasses import dataclass

import msgspec
import numpy as np

from lighthouse.errors import SceneError
from lighthouse.scene import material_maps
from lighthouse.scene.mesh_files import FilePart, MeshFile
from lighthouse.scene.meshes import NormalsError
from lighthouse.scene.model import Material
from lighthouse.scene.samplers import Sampler
from lighthouse.scene.source import format_path

KEYS = (
    "color", "ka", "kd", "ks", "shininess", "metallic", "roughness", "emissive", "alpha", "alpha_mode",
    "alpha_cutoff", "double_sided", "albedo_map", "albedo_wrap",
)  # fmt: skip
# A glTF's, by name:
FILE_KEYS = ("metallic", "roughness", "emissive", "alpha", "alpha_mode", "alpha_cutoff", "double_sided")


@dataclass(frozen=True)
class PartMaterial:
    material: Material
    image: np.ndarray | None  # the file's own texture when no albedo_map is written
    source: str  # scene, file, default, or a mix such as "scene color, file texture"
    unused: tuple[str, ...]  # what the file's material has that the lighting models cannot use
    maps: tuple[tuple[str, np.ndarray, Sampler], ...] = ()  # its other maps (scene/material_maps.py)
    occlusion_strength: float = 1.0
    normal_scale: float = 1.0
    second_maps: tuple[str, ...] = ()  # the maps that read the mesh's second set of coordinates
    albedo_filters: tuple[str, str] | None = None  # the file's texture's (mag, min), where it is drawn


def _written(src, path: tuple) -> bool:
    return any(p[: len(path)] == path for p in src.values)


def part_material(src, i: int, obj, part: FilePart) -> PartMaterial:
    """The material of one part of object ``i``, key by key (see the module's precedence)."""
    own = obj.parts.get(part.name) if obj.parts else None
    fm = part.material
    file_color = fm.color if fm is not None else None
    if file_color is None and part.mesh.colors is not None:
        file_color = (1.0, 1.0, 1.0)  # vertex colours are the colour; nothing scales them
    file_image = fm.image if fm is not None else None
    values, sources = {}, {}
    for key in KEYS:
        if own is not None and _written(src, ("objects", i, "parts", part.name, "material", key)):
            values[key], sources[key] = getattr(own.material, key), "scene"
        elif _written(src, ("objects", i, "material", key)):
            values[key], sources[key] = getattr(obj.material, key), "scene"
        elif key == "color" and file_color is not None:
            values[key], sources[key] = tuple(file_color), "file"
        elif key == "albedo_wrap" and fm is not None and file_image is not None:
            values[key], sources[key] = fm.sampler.wrap, "file"
        elif key in FILE_KEYS and fm is not None and getattr(fm, key) is not None:
            values[key], sources[key] = getattr(fm, key), "file"
        else:
            values[key], sources[key] = getattr(Material(), key), "default"
    image = None
    unused = list(fm.unused) if fm is not None else []
    if obj.shading.model == "physical":  # the factors are its own inputs (their texture a map)
        unused = [u for u in unused if u != "metallic-roughness"]
    # albedo_map: null written in the scene turns the file's texture off (the scene's word wins).
    if values["albedo_map"] is None and sources["albedo_map"] != "scene" and file_image is not None:
        if part.mesh.uvs is not None:
            image, sources["albedo_map"] = file_image, "file"
        else:
            unused.append("a base colour texture without texcoords")
    maps = fm.maps if fm is not None else ()
    if obj.shading.model != "physical" and any(k == "metallic-roughness" for k, _, _ in maps):
        unused.append("metallic-roughness texture")  # the physical model's input alone
        maps = tuple(m for m in maps if m[0] != "metallic-roughness")
    second = fm.second_maps if fm is not None else ()
    if part.mesh.uvs2 is None and any(k in second for k, _, _ in maps):
        unused += [f"{kind} map (no texcoords)" for kind, _, _ in maps if kind in second]
        maps = tuple(m for m in maps if m[0] not in second)
    if maps and part.mesh.uvs is None:
        unused += [f"{kind} map (no texcoords)" for kind, _, _ in maps]
        maps = ()
    elif maps:
        kinds = {k: material_maps.TABLE[k] for k, _, _ in maps}
        if obj.shading.space == "screen":  # the geometry buffer holds a normal, no other map's value
            unused += [f"{k} map (not drawn in screen space)" for k, kind in kinds.items() if not kind.screen]
            maps = tuple(m for m in maps if kinds[m[0]].screen)
        if obj.shading.precision != "fragment":  # one normal a vertex or a face: no bump to draw
            said = f"drawn per fragment only, not at {obj.shading.precision} precision"
            unused += [f"{k} map ({said})" for k, _, _ in maps if not kinds[k].per_vertex]
            maps = tuple(m for m in maps if kinds[m[0]].per_vertex)
    used = [("color", sources["color"])]
    if values["albedo_map"] is not None or image is not None or sources["albedo_map"] == "scene":
        used.append(("texture", sources["albedo_map"]))
    kinds = {s for _, s in used}
    text = kinds.pop() if len(kinds) == 1 else ", ".join(f"{s} {name}" for name, s in used)
    strength = fm.occlusion_strength if fm is not None else 1.0
    scale = fm.normal_scale if fm is not None else 1.0
    material = msgspec.structs.replace(obj.material, **values)
    second = tuple(k for k in second if any(m[0] == k for m in maps))
    # The file's texture's filters go with it; a scene's own albedo_map is read trilinear.
    filters = (fm.sampler.mag, fm.sampler.min) if image is not None else None
    return PartMaterial(material, image, text, tuple(unused), tuple(maps), strength, scale, second, filters)


def file_parts(file, i: int, res, name: str) -> list[tuple[FilePart, PartMaterial, np.ndarray | None]]:
    """(part, material, albedo image) for each part of object ``i``'s mesh file; every failure is a
    located SceneError (the mesh key for the file's own, the key that asked for the rest)."""
    obj, src = file.scene.objects[i], file.source
    try:
        mesh: MeshFile = res.meshes.file(obj.mesh, res.access(file), obj.normals, obj.crease_angle)
    except NormalsError as exc:
        raise src.error(("objects", i, "normals"), str(exc)) from None
    except SceneError as exc:
        raise src.error(("objects", i, "mesh"), str(exc)) from None
    where = ("objects", i, "mesh")
    res.advice.extend(f"{src.where(where)}: {format_path(where)}: {w}" for w in mesh.warnings)
    names = [p.name for p in mesh.parts]
    for unknown in [n for n in (obj.parts or {}) if n not in names]:
        raise src.error(
            ("objects", i, "parts", unknown),
            f"{name}: '{obj.mesh}' has no part named '{unknown}' (its parts: {', '.join(names)})",
            at_key=True,
        )
    out = []
    for part in mesh.parts:
        pm = part_material(src, i, obj, part)
        image = pm.image
        if pm.material.albedo_map is not None:
            where = ("objects", i, "parts", part.name, "material", "albedo_map")
            where = where if where in src.values else ("objects", i, "material", "albedo_map")
            if part.mesh.uvs is None:
                whose = f"its mesh '{obj.mesh}'" if len(names) == 1 else f"part '{part.name}' of '{obj.mesh}'"
                raise src.error(where, f"{name}: {whose} has no UVs to sample an albedo map with")
            try:
                image = res.images.get(pm.material.albedo_map, res.access(file))
            except SceneError as exc:
                raise src.error(where, str(exc)) from None
        out.append((part, pm, image))
    return out
