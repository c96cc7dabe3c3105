"""A glTF 2.0 file read by its specification, once gltf_shapes.py has checked its JSON: the parts
(each primitive of each node of the scene, placed by the node's matrix or TRS through its
parents) with their vertex data and their materials, by index.

What the spec says and a general loader loses (issue #26):
- accessors of every component type the spec allows, ``normalized`` integers, ``byteStride`` and
  sparse substitutions (3.6.2);
- COLOR_0 (VEC3 or VEC4; float, or normalized unsigned byte or short) is linear and multiplies
  the base colour, material or not (3.7.2.1); the texture coordinates are the set the base colour
  texture names (``texCoord``);
- a material's factors exactly as written, by index, named or not; a primitive without a material
  has the spec's default one (base colour factor 1: its vertex colours as they are);
- a primitive without normals is drawn flat (3.7.2.1: "client implementations MUST calculate flat
  normals"); triangle strips and fans are triangulated with their winding (3.7.2.1).
"""

from __future__ import annotations

import base64
import io
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from lighthouse import limits
from lighthouse.errors import SceneError
from lighthouse.scene import material_maps, samplers
from lighthouse.scene.gltf_data import COMPONENTS, TYPES

DTYPES = {5120: "i1", 5121: "u1", 5122: "<i2", 5123: "<u2", 5125: "<u4", 5126: "<f4"}
TRIANGLES, STRIP, FAN = 4, 5, 6
REPEAT = 10497  # a sampler's default wrap (scene/samplers.py has the others)


@dataclass(frozen=True)
class Primitive:
    """One primitive of one node, as the file gives it (positions in the node's space)."""

    label: str  # the part's name before numbering: the node's, else its mesh's, else node<i>, and
    # for the k-th primitive (from 0) of a mesh with several, k > 0, that name with _<k>
    node: int
    key: tuple[int, int]  # (mesh, primitive): nodes sharing a mesh share its arrays
    matrix: np.ndarray  # 4x4, the node's world matrix in the file
    positions: np.ndarray  # (n, 3)
    normals: np.ndarray | None
    faces: np.ndarray  # (m, 3) int64
    uvs: np.ndarray | None  # (n, 2), v up (lighthouse's), from the set the base colour texture reads
    colors: np.ndarray | None  # (n, 3) linear
    tangents: np.ndarray | None  # (n, 4): TANGENT, a normal map's frame (w the handedness)
    uvs2: np.ndarray | None  # (n, 2), v up: the second set (and transform) the material's maps read
    material: int | None  # index into materials


class GltfFile:
    """The document's bytes, read lazily: each buffer once, each accessor as float64."""

    def __init__(self, doc: dict, binary: bytes | None, beside: dict[str, Path], shown: str) -> None:
        self.doc, self.binary, self.beside, self.shown = doc, binary, beside, shown
        self._buffers: dict[int, bytes] = {}
        self.warnings: list[str] = []  # textures that could not be read, drawn without
        self.skipped = 0  # primitives() counts the drawn primitives of points and lines, which no pass draws

    def error(self, where: str, text: str) -> SceneError:
        return SceneError(f"mesh file {self.shown}: {where}: {text}")

    def buffer(self, i: int) -> bytes:
        if i not in self._buffers:
            b = self.doc["buffers"][i]
            uri = b.get("uri")
            if uri is None:
                data = self.binary or b""
            elif uri.startswith("data:"):
                data = base64.b64decode(uri[uri.find("base64,") + 7 :])
            else:
                data = self.beside[uri].read_bytes()  # held to the access policy by mesh_checks
            if len(data) < b["byteLength"]:
                raise self.error(f"buffers[{i}]", f"holds {len(data)} of its {b['byteLength']} bytes")
            self._buffers[i] = data
        return self._buffers[i]

    def _elements(self, view: int | None, offset: int, count: int, comp: int, n: int) -> np.ndarray:
        """(count, n) of the component type, read from ``view`` at ``offset`` with its stride."""
        if view is None:
            return np.zeros((count, n), DTYPES[comp])  # 3.6.2.3: an accessor without a view is zeros
        v = self.doc["bufferViews"][view]
        data = self.buffer(v["buffer"])
        item = np.dtype(DTYPES[comp]).itemsize
        stride = v.get("byteStride") or item * n
        start = v.get("byteOffset", 0) + offset
        return np.ndarray((count, n), DTYPES[comp], data, start, (stride, item))

    def accessor(self, k: int, normalized: bool | None = None) -> np.ndarray:
        """(count, components) float64; integers mapped to [0, 1] or [-1, 1] where normalized
        (``normalized``: the attribute's semantics decide, else the accessor's own flag)."""
        a = self.doc["accessors"][k]
        comp, n, count = a["componentType"], TYPES[a["type"]], a["count"]
        values = self._elements(a.get("bufferView"), a.get("byteOffset", 0), count, comp, n)
        if "sparse" in a:
            values = values.copy()
            s, at = a["sparse"], f"accessors[{k}].sparse"
            idx = s["indices"]
            where = self._elements(
                idx["bufferView"], idx.get("byteOffset", 0), s["count"], idx["componentType"], 1
            )
            where = where[:, 0].astype(np.int64)
            if where.max() >= count:
                raise self.error(f"{at}.indices", f"substitutes element {where.max()} of {count}")
            if np.any(np.diff(where) <= 0):
                raise self.error(f"{at}.indices", "are not strictly increasing (glTF 2.0 requires it)")
            vals = s["values"]
            values[where] = self._elements(vals["bufferView"], vals.get("byteOffset", 0), s["count"], comp, n)
        out = values.astype(np.float64)
        if comp != 5126 and (a.get("normalized", False) if normalized is None else normalized):
            bits = COMPONENTS[comp][1] * 8
            if comp in (5121, 5123, 5125):
                out /= 2.0**bits - 1
            else:
                out = np.maximum(out / (2.0 ** (bits - 1) - 1), -1.0)
        return out

    def image_bytes(self, i: int) -> bytes | None:
        """images[i] as its file encodes it (a buffer view of any buffer, a data: URI or a file
        beside), or None for a file that is missing (mesh_checks warned of it)."""
        item = self.doc["images"][i]
        if "bufferView" in item:
            v = self.doc["bufferViews"][item["bufferView"]]
            start = v.get("byteOffset", 0)
            return self.buffer(v["buffer"])[start : start + v["byteLength"]]
        uri = item["uri"]  # check_shapes holds that an image has one or the other
        if uri.startswith("data:"):
            return base64.b64decode(uri.split(",", 1)[1])
        path = self.beside.get(uri)
        return None if path is None else path.read_bytes()

    def image(self, i: int, what: str) -> np.ndarray | None:
        """(H, W, 4) uint8 RGBA of images[i], row 0 at the top (its size was checked from its
        header), or None for a file that is missing (mesh_checks warned of it) or not an image."""
        from lighthouse.scene.images import open_image

        data = self.image_bytes(i)
        if data is None:
            return None
        try:
            with open_image(io.BytesIO(data), what) as im:
                a = np.ascontiguousarray(np.asarray(im.convert("RGBA"), dtype=np.uint8))
        except (SceneError, OSError, ValueError, SyntaxError):
            # As a missing one: drawn without, as a viewer draws it, and said (--strict: an error).
            self.warnings.append(
                f"mesh file {self.shown}: {what} is not a readable image; its material is drawn without it"
            )
            return None
        a.setflags(write=False)
        return a


def scene_nodes(doc: dict) -> list[int]:
    """The nodes the file's scene draws (its ``scene``, else the first; without scenes, every root),
    in the file's order."""
    nodes = doc.get("nodes") or []
    scenes = doc.get("scenes") or []
    if scenes:
        roots = scenes[doc.get("scene", 0)].get("nodes", [])
    else:
        children = {c for n in nodes for c in n.get("children", [])}
        roots = [i for i in range(len(nodes)) if i not in children]
    seen, stack = set(), list(roots)
    while stack:
        i = stack.pop()
        if i not in seen:
            seen.add(i)
            stack.extend(nodes[i].get("children", []))
    return sorted(seen)


def _faces(f: GltfFile, prim: dict, count: int, at: str) -> np.ndarray | None:
    """(m, 3) triangles of a triangle, strip or fan primitive (3.7.2.1's orders); None for points
    and lines, which are not drawn."""
    mode = prim.get("mode", TRIANGLES)
    if mode not in (TRIANGLES, STRIP, FAN):
        return None
    k = prim.get("indices")
    idx = np.arange(count) if k is None else f.accessor(k)[:, 0].astype(np.int64)
    if len(idx) and idx.max() >= count:
        raise f.error(
            f"{at}.indices",
            f"accessors[{k}] holds the vertex index {idx.max()}, past the {count} vertices of POSITION",
        )
    if mode == TRIANGLES:
        return idx.reshape(-1, 3)
    t = np.arange(max(len(idx) - 2, 0))
    if mode == STRIP:  # triangle i: p_i, p_{i+1+i%2}, p_{i+2-i%2}, keeping every other's winding
        return np.stack([idx[t], idx[t + 1 + t % 2], idx[t + 2 - t % 2]], axis=1)
    return np.stack([idx[t + 1], idx[t + 2], np.full_like(t, idx[0])], axis=1)  # a fan: p_{i+1}, p_{i+2}, p_0


def _base_texture(doc: dict, material: int | None) -> dict:
    if material is None:
        return {}
    return (doc["materials"][material].get("pbrMetallicRoughness") or {}).get("baseColorTexture") or {}


def _texcoord_set(doc: dict, material: int | None) -> int:
    return _texcoord_of(_base_texture(doc, material))


def texture_transform(uv: np.ndarray, transform: dict) -> np.ndarray:
    """KHR_texture_transform's uv' = T R S uv, in glTF's texture space (v down): S the scale, R a
    rotation by ``rotation`` radians ([[cos, sin], [-sin, cos]] by rows), T the offset. The README's
    GLSL listing builds the transpose (its mat3 is by columns); glTF issue 1563 says so, and the
    Sample Viewer, Babylon, three.js and Blender all rotate as here: counter-clockwise as the image
    is seen (v down). Exact on the vertices: the map is affine, so interpolating the transformed
    coordinates is the same."""
    sx, sy = transform.get("scale", (1.0, 1.0))
    r = transform.get("rotation", 0.0)
    ox, oy = transform.get("offset", (0.0, 0.0))
    c, s = np.cos(r), np.sin(r)
    u, v = uv[:, 0] * sx, uv[:, 1] * sy
    return np.column_stack([c * u + s * v + ox, -s * u + c * v + oy])


def primitives(f: GltfFile, worlds: np.ndarray) -> list[Primitive]:
    """Every drawn primitive of the scene's nodes, in node order then primitive order; each
    primitive's arrays read once, however many nodes draw its mesh."""
    doc, out, read = f.doc, [], {}
    meshes = doc.get("meshes") or []
    for i in scene_nodes(doc):
        node = doc["nodes"][i]
        if "mesh" not in node:
            continue
        mesh = meshes[node["mesh"]]
        label = node.get("name") or mesh.get("name") or f"node{i}"
        for j, prim in enumerate(mesh["primitives"]):
            key = (node["mesh"], j)
            if key not in read:
                read[key] = _arrays(f, prim, f"meshes[{key[0]}].primitives[{j}]")
            if read[key] is None:
                f.skipped += prim.get("mode", TRIANGLES) not in (TRIANGLES, STRIP, FAN)
                continue
            name = f"{label}_{j}" if j else label  # the second primitive of a mesh: <name>_1, ...
            out.append(Primitive(name, i, key, worlds[i], *read[key], prim.get("material")))
    return out


def _arrays(f: GltfFile, prim: dict, at: str) -> tuple | None:
    """(positions, normals, faces, uvs, colors, tangents, uvs2) of a primitive, or None where it
    draws no triangle; uvs2 the second set its material's maps read (Material.second_uv). TANGENT
    is read only beside NORMAL: without normals, 3.7.2.1 says to ignore it."""
    attrs = prim["attributes"]
    positions = f.accessor(attrs["POSITION"])
    faces = _faces(f, prim, len(positions), at)
    if faces is None or len(faces) == 0:
        return None
    i = prim.get("material")
    uvs = _uv_set(f, attrs, (_texcoord_set(f.doc, i), _transform_of(_base_texture(f.doc, i))))
    second = material(f.doc, i).second_uv
    uvs2 = None if second is None else _uv_set(f, attrs, second)
    colors = f.accessor(attrs["COLOR_0"], normalized=True)[:, :3] if "COLOR_0" in attrs else None
    normals = f.accessor(attrs["NORMAL"]) if "NORMAL" in attrs else None
    tangents = f.accessor(attrs["TANGENT"]) if "TANGENT" in attrs and normals is not None else None
    return positions, normals, faces, uvs, colors, tangents, uvs2


def _uv_set(f: GltfFile, attrs: dict, uv: tuple[int, dict | None]) -> np.ndarray | None:
    """TEXCOORD_<set> moved by its KHR_texture_transform, v up (lighthouse's); None if absent."""
    k, transform = uv
    key = f"TEXCOORD_{k}"
    if key not in attrs:
        return None
    uvs = f.accessor(attrs[key], normalized=True)
    if transform is not None:
        uvs = texture_transform(uvs, transform)
    return np.column_stack([uvs[:, 0], 1.0 - uvs[:, 1]])  # glTF's v runs down


@dataclass(frozen=True)
class Material:
    """A glTF material as its file writes it, and what of it no lighting model here draws."""

    name: str | None
    color: tuple[float, float, float]  # baseColorFactor's RGB, exact
    texture: tuple[int, samplers.Sampler] | None  # (images index, its sampler: scene/samplers.py)
    unused: tuple[str, ...]  # "metallic-roughness": the factors, which only the physical model draws
    metallic: float = 1.0  # the spec's defaults (3.9.2)
    roughness: float = 1.0
    emissive: tuple[float, float, float] = (0.0, 0.0, 0.0)  # emissiveFactor x emissiveStrength
    alpha: tuple[float, str, float] = (1.0, "opaque", 0.5)  # factor[3], mode, cutoff
    double_sided: bool = False  # 3.9.5: a single-sided material's back faces are culled
    maps: tuple[tuple[str, int, samplers.Sampler], ...] = ()  # (material_maps kind, images index, sampler)
    occlusion_strength: float = 1.0
    normal_scale: float = 1.0  # normalTexture.scale: the map's x and y times it
    # The maps that read a second set of texture coordinates, and that set: (texCoord, transform),
    # the first pair a map names other than the base colour texture's (a baked occlusion map's).
    second_maps: tuple[str, ...] = ()
    second_uv: tuple[int, dict | None] | None = None


# 3.9.6: a primitive without a material has the default one, single-sided like any by default
DEFAULT = Material(None, (1.0, 1.0, 1.0), None, ())


def material(doc: dict, i: int | None) -> Material:
    if i is None:
        return DEFAULT
    m = doc["materials"][i]
    pbr = m.get("pbrMetallicRoughness") or {}
    unused = []
    if "metallicFactor" in pbr or "roughnessFactor" in pbr:
        unused.append("metallic-roughness")
    tex = pbr.get("baseColorTexture")
    texture = None if tex is None else _texture(doc, tex)
    maps, second_maps, second = [], [], None
    first = (_texcoord_set(doc, i), _transform_of(tex or {}))
    for kind in material_maps.TABLE.values():
        info = kind.info(m)
        if info is None:
            continue
        # A part has two sets of texture coordinates: the base colour texture's and the first other
        # pair (set, transform) a map names. A map on a third is not drawn, nor a normal map on the
        # second (its tangent frame is the first set's).
        uv = (_texcoord_of(info), _transform_of(info))
        if uv != first and second is None and not kind.normal:
            second = uv
        if uv != first and (uv != second or kind.normal):
            unused.append(f"{kind.name} map (its own texture coordinates)")
            continue
        ref = _texture(doc, info)
        if ref is None:
            unused.append(f"{kind.name} map (no image)")
            continue
        maps.append((kind.name, *ref))
        if uv != first:
            second_maps.append(kind.name)
    strength = float((m.get("occlusionTexture") or {}).get("strength", 1.0))
    scale = float((m.get("normalTexture") or {}).get("scale", 1.0))
    factor = pbr.get("baseColorFactor", [1.0, 1.0, 1.0, 1.0])
    color = tuple(float(c) for c in factor[:3])
    metal, rough = float(pbr.get("metallicFactor", 1.0)), float(pbr.get("roughnessFactor", 1.0))
    ext = (m.get("extensions") or {}).get("KHR_materials_emissive_strength") or {}
    emissive_strength = float(ext.get("emissiveStrength", 1.0))
    emissive = tuple(float(c) * emissive_strength for c in m.get("emissiveFactor", [0.0, 0.0, 0.0]))
    mode = str(m.get("alphaMode", "OPAQUE")).lower()  # gltf_shapes allowed OPAQUE, MASK and BLEND
    alpha = (float(factor[3]) if len(factor) > 3 else 1.0, mode, float(m.get("alphaCutoff", 0.5)))
    return Material(
        m.get("name"), color, texture, tuple(unused), metal, rough, emissive, alpha,
        double_sided=bool(m.get("doubleSided", False)), maps=tuple(maps), occlusion_strength=strength,
        normal_scale=scale, second_maps=tuple(second_maps), second_uv=second if second_maps else None,
    )  # fmt: skip


def _texture(doc: dict, info: dict) -> tuple[int, samplers.Sampler] | None:
    """(images index, its sampler: scene/samplers.py, wrap and filters) of a textureInfo; None
    where its texture has no image."""
    t = doc["textures"][info["index"]]
    s = doc["samplers"][t["sampler"]] if "sampler" in t else {}
    wrap = (samplers.BY_GLTF[s.get("wrapS", REPEAT)], samplers.BY_GLTF[s.get("wrapT", REPEAT)])
    mag = samplers.FILTER_BY_GL[s["magFilter"]] if "magFilter" in s else "linear"
    lo = samplers.FILTER_BY_GL[s["minFilter"]] if "minFilter" in s else "linear-mipmap-linear"
    return (t["source"], samplers.Sampler(wrap, mag, lo)) if "source" in t else None


def _texcoord_of(info: dict) -> int:
    transform = (info.get("extensions") or {}).get("KHR_texture_transform") or {}
    return transform.get("texCoord", info.get("texCoord", 0))  # the extension's set overrides


def _transform_of(info: dict) -> dict | None:
    t = (info.get("extensions") or {}).get("KHR_texture_transform")
    return None if t is None else {k: v for k, v in t.items() if k != "texCoord"}


def image_name(doc: dict, i: int) -> str:
    from urllib.parse import unquote

    item = doc["images"][i]
    uri = item.get("uri", "")
    file = "" if uri.startswith("data:") else unquote(uri)  # an embedded image's URI is its bytes
    return limits.cut(item.get("name") or file or f"images[{i}]")
