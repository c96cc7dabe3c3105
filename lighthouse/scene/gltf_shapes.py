"""A glTF document's JSON checked against the glTF 2.0 schema's shapes before anything uses it:
the types, ranges and index bounds of every field lighthouse and trimesh read, with bounds on the
JSON's depth and size (gltf_json.py), on the bytes its accessors and views ask for (gltf_data.py),
on its vertices, triangles, node depth and parts (here and gltf_nodes.py). A malformed file would
otherwise fail deep inside trimesh or our own readers (an AttributeError, an assert, a LinAlgError,
a 12 GB allocation, a minute composing a chain of nodes); here it is one SceneError naming the file
and the field (``mesh file Duck.glb: accessors[3].count: ...``). The sections are checked in the
order they depend on each other (buffers, the views into them, the accessors reading the views,
the meshes using the accessors, the nodes placing the meshes), so each may rely on those before it.
"""

from __future__ import annotations

import re

from lighthouse import limits
from lighthouse.errors import SceneError
from lighthouse.scene import samplers
from lighthouse.scene.gltf_data import (
    COMPONENTS,
    UNSIGNED,
    check_accessors,
    check_buffers,
    check_index_values,
    check_views,
    file_uri,
)
from lighthouse.scene.gltf_fields import F32, POSITIVE, Doc, got, is_number
from lighthouse.scene.gltf_json import parse_json
from lighthouse.scene.gltf_nodes import check_nodes, check_scenes

__all__ = ["check_shapes", "parse_json"]  # mesh_checks reads both from here

# The attributes trimesh reads, as glTF 2.0 (3.7.2.1) allows them: (types, component types).
ATTRIBUTES = {
    "POSITION": (("VEC3",), (5126,)),
    "NORMAL": (("VEC3",), (5126,)),
    "TANGENT": (("VEC4",), (5126,)),
    "TEXCOORD": (("VEC2",), (5126, 5121, 5123)),
    "COLOR": (("VEC3", "VEC4"), (5126, 5121, 5123)),
}
TRIANGLES, STRIP = 4, 5
MODES = (0, 1, 2, 3, 4, 5, 6)  # points, lines, line loop, line strip, triangles, strip, fan
WRAPS = tuple(samplers.BY_GLTF)  # scene/samplers.py, the one table
MAG_FILTERS = tuple(samplers.FILTERS[n].gl for n in samplers.MAG_FILTERS)
MIN_FILTERS = tuple(f.gl for f in samplers.FILTERS.values())
ARRAYS = (
    "accessors", "animations", "buffers", "bufferViews", "cameras", "images", "materials",
    "meshes", "nodes", "samplers", "scenes", "skins", "textures",
)  # fmt: skip


def _asset(d: Doc) -> None:
    asset = d.obj(d.doc, "asset", "", required=True)
    version = d.string(asset, "version", "asset", required=True)
    if not re.fullmatch(r"[0-9]+\.[0-9]+", version):
        raise d.error("asset.version", f"expected a version such as '2.0', got {got(version)}")
    if version.split(".")[0].lstrip("0") != "2":  # compared as text: int() refuses 5000 digits
        raise d.error("asset.version", f"{limits.cut(version)}: only glTF 2 files are read")
    for key in ("minVersion", "generator", "copyright"):
        d.string(asset, key, "asset")
    for key in ("extensionsUsed", "extensionsRequired"):
        ok = lambda v: isinstance(v, list) and all(isinstance(x, str) for x in v)  # noqa: E731
        d.value(d.doc, key, "", ok, "a list of strings")
    for k, name in enumerate(d.doc.get("extensionsRequired") or []):
        # 3.12: a loader that does not support a required extension must not load the file (a
        # Draco-compressed mesh drawn without Draco is no mesh at all).
        raise d.error(
            f"extensionsRequired[{k}]",
            f"{limits.cut(name)}: the file requires an extension lighthouse does not read "
            "(glTF 2.0 says not to draw it without)",
        )
    d.obj(d.doc, "extensions", "")
    for key in ARRAYS:
        d.items(key)


def _images(d: Doc) -> None:
    for i, im in enumerate(d.items("images")):
        at = f"images[{i}]"
        uri = d.string(im, "uri", at)
        view = d.index(im, "bufferView", at, "bufferViews")
        d.string(im, "mimeType", at)
        if uri is not None and view is not None:
            raise d.error(at, "has both a uri and a bufferView (glTF 2.0 allows one)")
        if uri is None and view is None:
            raise d.error(at, "has neither a uri nor a bufferView")
        if uri is not None and not uri.startswith("data:"):
            file_uri(d, uri, f"{at}.uri")


def _textures(d: Doc) -> None:
    for i, s in enumerate(d.items("samplers")):
        at = f"samplers[{i}]"
        d.choice(s, "magFilter", at, MAG_FILTERS)
        d.choice(s, "minFilter", at, MIN_FILTERS)
        d.choice(s, "wrapS", at, WRAPS)
        d.choice(s, "wrapT", at, WRAPS)
    for i, t in enumerate(d.items("textures")):
        d.index(t, "sampler", f"textures[{i}]", "samplers")
        d.index(t, "source", f"textures[{i}]", "images")


def _texture_info(d: Doc, obj: dict, key: str, at: str) -> dict | None:
    info = d.obj(obj, key, at)
    if info is not None:
        d.index(info, "index", f"{at}.{key}", "textures", required=True)
        d.integer(info, "texCoord", f"{at}.{key}")
        ext = d.obj(info, "extensions", f"{at}.{key}") or {}
        t = d.obj(ext, "KHR_texture_transform", f"{at}.{key}.extensions")
        if t is not None:  # read by gltf_read.texture_transform
            ta = f"{at}.{key}.extensions.KHR_texture_transform"
            d.numbers(t, "offset", ta, 2)
            d.number(t, "rotation", ta)
            d.numbers(t, "scale", ta, 2)
            d.integer(t, "texCoord", ta)
    return info


def _materials(d: Doc) -> None:
    for i, m in enumerate(d.items("materials")):
        at = f"materials[{i}]"
        pbr = d.obj(m, "pbrMetallicRoughness", at)
        if pbr is not None:
            p = f"{at}.pbrMetallicRoughness"
            d.numbers(pbr, "baseColorFactor", p, 4, 0, 1)
            d.number(pbr, "metallicFactor", p, 0, 1)
            d.number(pbr, "roughnessFactor", p, 0, 1)
            _texture_info(d, pbr, "baseColorTexture", p)
            _texture_info(d, pbr, "metallicRoughnessTexture", p)
        if (normal := _texture_info(d, m, "normalTexture", at)) is not None:
            d.number(normal, "scale", f"{at}.normalTexture")
        if (occlusion := _texture_info(d, m, "occlusionTexture", at)) is not None:
            d.number(occlusion, "strength", f"{at}.occlusionTexture", 0, 1)
        _texture_info(d, m, "emissiveTexture", at)
        d.numbers(m, "emissiveFactor", at, 3, 0, 1)
        ext = d.obj(m.get("extensions") or {}, "KHR_materials_emissive_strength", f"{at}.extensions")
        if ext is not None:  # read by gltf_read.material
            d.number(ext, "emissiveStrength", f"{at}.extensions.KHR_materials_emissive_strength", 0)
        d.choice(m, "alphaMode", at, ("OPAQUE", "MASK", "BLEND"))
        d.number(m, "alphaCutoff", at, 0)
        d.boolean(m, "doubleSided", at)
        for obj, where in ((m, at), (pbr or {}, f"{at}.pbrMetallicRoughness")):
            for key, v in obj.items():  # trimesh makes every list of a material a float array
                bad = [x for x in v if not is_number(x)] if isinstance(v, list) else []
                if bad:
                    raise d.error(f"{where}.{key}", f"expected a list of numbers, got {got(bad[0])} in it")


def _cameras(d: Doc) -> None:
    for i, cam in enumerate(d.items("cameras")):
        at = f"cameras[{i}]"
        kind = d.choice(cam, "type", at, ("perspective", "orthographic"), required=True)
        p, at = d.obj(cam, kind, at, required=True), f"{at}.{kind}"
        if kind == "perspective":
            for key in ("yfov", "znear", "aspectRatio", "zfar"):
                d.number(p, key, at, POSITIVE, required=key in ("yfov", "znear"))
        else:
            for key, lo in (("xmag", -F32), ("ymag", -F32), ("zfar", POSITIVE), ("znear", 0)):
                d.number(p, key, at, lo, required=True)


def _attributes(d: Doc, attrs: dict, at: str, accessors) -> int:
    """The primitive's vertex count: every attribute has one element a vertex, and those trimesh
    reads are of the types glTF 2.0 allows them."""
    for name in attrs:
        d.index(attrs, name, at, "accessors")
    vertices = accessors[attrs["POSITION"]][2]
    for name, k in attrs.items():
        comp, kind, count = accessors[k][:3]
        kinds, comps = ATTRIBUTES.get(name.split("_")[0] if "_" in name else name, (None, ()))
        if kinds is not None and (kind not in kinds or comp not in comps):
            raise d.error(
                f"{at}.{name}",
                f"accessors[{k}] is {kind} of {COMPONENTS[comp][0]}; {name} is {' or '.join(kinds)} "
                f"of {' or '.join(COMPONENTS[c][0] for c in comps)}",
            )
        if count != vertices:
            raise d.error(
                f"{at}.{name}", f"accessors[{k}] has {count} elements for the {vertices} vertices of POSITION"
            )
    return vertices


def _primitive(d: Doc, p, pa: str, accessors) -> tuple[int, int, int | None, int]:
    """(vertices, triangles, indices accessor, mode) of a primitive whose fields have been checked."""
    if not isinstance(p, dict):
        raise d.error(pa, f"expected an object, got {got(p)}")
    d.obj(p, "extensions", pa)
    attrs = d.obj(p, "attributes", pa, required=True)
    if "POSITION" not in attrs:
        raise d.error(f"{pa}.attributes", "has no POSITION")
    vertices = _attributes(d, attrs, f"{pa}.attributes", accessors)
    mode = d.choice(p, "mode", pa, MODES, default=TRIANGLES)
    d.index(p, "material", pa, "materials")
    d.value(p, "targets", pa, lambda v: isinstance(v, list), "a list")
    indices = d.index(p, "indices", pa, "accessors")
    count = vertices if indices is None else accessors[indices][2]
    if indices is not None:
        comp, kind = accessors[indices][:2]
        if kind != "SCALAR" or comp not in UNSIGNED:
            raise d.error(
                f"{pa}.indices",
                f"accessors[{indices}] is {kind} of {COMPONENTS[comp][0]}; indices are SCALAR of "
                "unsigned byte, short or int",
            )
    if mode == TRIANGLES and count % 3:
        if indices is None:
            raise d.error(f"{pa}.attributes.POSITION", f"{count} vertices are not whole triangles")
        raise d.error(f"{pa}.indices", f"accessors[{indices}] holds {count} indices, not whole triangles")
    triangles = count // 3 if mode == TRIANGLES else max(count - 2, 0) if mode == STRIP else 0
    return vertices, triangles, indices, mode


def _meshes(d: Doc, accessors) -> tuple[list[tuple[str, int, int]], list[int]]:
    """(place, indices accessor, vertex count) of each indexed triangle primitive, and each mesh's
    number of primitives; the file's vertices and triangles within the mesh budget of every mesh
    file (limits.MAX_MESH_VERTICES, MAX_MESH_FACES: trimesh and lighthouse build each mesh once)."""
    indexed, primitives, vertices, triangles = [], [], 0, 0
    for i, m in enumerate(d.items("meshes")):
        at = f"meshes[{i}]"
        ok = lambda v: isinstance(v, list) and len(v) > 0  # noqa: E731
        prims = d.value(m, "primitives", at, ok, "a list of primitives", required=True)
        for j, p in enumerate(prims):
            pa = f"{at}.primitives[{j}]"
            v, t, indices, mode = _primitive(d, p, pa, accessors)
            vertices, triangles = vertices + v, triangles + t
            if vertices > limits.MAX_MESH_VERTICES:
                raise d.error(
                    f"{pa}.attributes.POSITION",
                    f"brings the file's vertices to {vertices}, over the limit of {limits.MAX_MESH_VERTICES}",
                )
            if triangles > limits.MAX_MESH_FACES:
                raise d.error(
                    f"{pa}.indices" if indices is not None else f"{pa}.attributes.POSITION",
                    f"brings the file's triangles to {triangles}, over the limit of {limits.MAX_MESH_FACES}",
                )
            if indices is not None and mode in (TRIANGLES, STRIP):  # the modes whose indices trimesh reads
                indexed.append((pa, indices, v))
        primitives.append(len(prims))
    return indexed, primitives


def check_shapes(doc: dict, shown: str, binary: bytes | None = None) -> None:
    """Raise SceneError (without location) naming ``shown`` and the field where ``doc`` does not
    have the glTF 2.0 schema's shape; ``binary`` is a GLB's binary chunk."""
    if not isinstance(doc, dict):
        raise SceneError(f"mesh file {shown}: its glTF JSON is not an object")
    d = Doc(doc, shown)
    _asset(d)
    buffers = check_buffers(d, binary)
    views = check_views(d, buffers)
    accessors = check_accessors(d, views)
    _images(d)
    _textures(d)
    _materials(d)
    _cameras(d)
    indexed, primitives = _meshes(d, accessors)
    check_scenes(d, check_nodes(d, primitives))
    check_index_values(d, indexed, accessors, views, buffers)
