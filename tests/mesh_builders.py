"""Mesh files written by the tests themselves (glTF by hand, so every field is the test's choice:
node hierarchy, materials, samplers, vertex colours; OBJ, PLY and STL as text or bytes)."""

from __future__ import annotations

import base64
import io
import json
import struct
from pathlib import Path

import numpy as np

FLOAT, UINT = 5126, 5125


def png_bytes(rgb, size=(4, 4)) -> bytes:
    from PIL import Image

    a = np.asarray(rgb, dtype=np.uint8)
    img = a if a.ndim == 3 else np.broadcast_to(a, (*size, 3)).copy()
    out = io.BytesIO()
    Image.fromarray(img).save(out, format="PNG")
    return out.getvalue()


def quad(size=1.0, z=0.0) -> dict:
    """A square facing +z, centred at the origin, UVs over [0, 1]."""
    s = size / 2
    return {
        "positions": [[-s, -s, z], [s, -s, z], [s, s, z], [-s, s, z]],
        "normals": [[0, 0, 1]] * 4,
        "uvs": [[0, 0], [1, 0], [1, 1], [0, 1]],
        "indices": [0, 1, 2, 0, 2, 3],
    }


# One triangle's positions, (0,0,0) (1,0,0) (0,1,0), as 36 bytes at the start of buffer view 0.
TRIANGLE_BYTES = struct.pack("<9f", 0, 0, 0, 1, 0, 0, 0, 1, 0)


def triangle_accessor(view: int = 0) -> dict:
    return {
        "bufferView": view,
        "componentType": 5126,
        "count": 3,
        "type": "VEC3",
        "min": [0, 0, 0],
        "max": [1, 1, 0],
    }


def write_gltf(path: Path, meshes, nodes, materials=(), images=(), samplers=(), textures=(), bin_name=None):
    """A glTF 2.0 file (.glb binary, or .gltf with its buffer as ``bin_name`` or a data URI).

    ``meshes``: dicts of positions, indices and optional normals, uvs (v up, as trimesh and
    lighthouse use: written flipped to glTF's v down), uvs2 (TEXCOORD_1), colors, tangents and material
    (an index).
    ``images``: PNG bytes, stored in the buffer.
    """
    blob = bytearray()
    views, accessors = [], []

    def add(data: bytes, **view) -> int:
        while len(blob) % 4:
            blob.append(0)
        views.append({"buffer": 0, "byteOffset": len(blob), "byteLength": len(data), **view})
        blob.extend(data)
        return len(views) - 1

    def accessor(values, kind: str, comp=FLOAT) -> int:
        a = np.asarray(values, dtype=np.float32 if comp == FLOAT else np.uint32)
        view = add(a.tobytes())
        acc = {"bufferView": view, "componentType": comp, "count": len(a), "type": kind}
        if kind == "VEC3" and comp == FLOAT:
            acc["min"], acc["max"] = a.min(axis=0).tolist(), a.max(axis=0).tolist()
        accessors.append(acc)
        return len(accessors) - 1

    doc_meshes = []
    for m in meshes:
        attrs = {"POSITION": accessor(m["positions"], "VEC3")}
        if m.get("normals") is not None:
            attrs["NORMAL"] = accessor(m["normals"], "VEC3")
        if m.get("uvs") is not None:
            uv = np.asarray(m["uvs"], dtype=np.float64)
            attrs["TEXCOORD_0"] = accessor(np.column_stack([uv[:, 0], 1 - uv[:, 1]]), "VEC2")
        if m.get("uvs2") is not None:
            uv = np.asarray(m["uvs2"], dtype=np.float64)
            attrs["TEXCOORD_1"] = accessor(np.column_stack([uv[:, 0], 1 - uv[:, 1]]), "VEC2")
        if m.get("colors") is not None:
            attrs["COLOR_0"] = accessor(m["colors"], "VEC3")
        if m.get("tangents") is not None:
            attrs["TANGENT"] = accessor(m["tangents"], "VEC4")
        prim = {"attributes": attrs, "indices": accessor(m["indices"], "SCALAR", UINT)}
        if m.get("material") is not None:
            prim["material"] = m["material"]
        doc_meshes.append({"name": m.get("name", f"mesh{len(doc_meshes)}"), "primitives": [prim]})
    doc_images = [{"bufferView": add(png), "mimeType": "image/png"} for png in images]
    roots = set(range(len(nodes))) - {c for n in nodes for c in n.get("children", [])}
    doc = {
        "asset": {"version": "2.0"},
        "scene": 0,
        "scenes": [{"nodes": sorted(roots)}],
        "nodes": list(nodes),
        "meshes": doc_meshes,
        "accessors": accessors,
        "bufferViews": views,
        "buffers": [{"byteLength": len(blob)}],
    }
    for key, items in (("materials", materials), ("images", doc_images), ("samplers", samplers)):
        if items:
            doc[key] = list(items)
    if textures:
        doc["textures"] = list(textures)
    path = Path(path)
    if path.suffix == ".glb":
        text = json.dumps(doc).encode()
        text += b" " * (-len(text) % 4)
        data = bytes(blob) + b"\0" * (-len(blob) % 4)
        total = 12 + 8 + len(text) + 8 + len(data)
        path.write_bytes(
            struct.pack("<4sII", b"glTF", 2, total)
            + struct.pack("<I4s", len(text), b"JSON")
            + text
            + struct.pack("<I4s", len(data), b"BIN\0")
            + data
        )
        return path
    if bin_name is None:
        doc["buffers"][0]["uri"] = "data:application/octet-stream;base64," + base64.b64encode(blob).decode()
    else:
        doc["buffers"][0]["uri"] = bin_name
        (path.parent / bin_name).write_bytes(bytes(blob))
    path.write_text(json.dumps(doc))
    return path


def box_triangles(size=1.0):
    """The 12 triangles of a cube as (positions, faces), one vertex per corner (as an STL has)."""
    import trimesh

    b = trimesh.creation.box(extents=(size, size, size))
    return np.asarray(b.vertices)[b.faces].reshape(-1, 3), np.arange(36).reshape(-1, 3)


def write_stl(path: Path, positions, faces) -> Path:
    """Binary STL: facet normals only, every corner its own vertex."""
    p = np.asarray(positions, dtype=np.float64)[np.asarray(faces)]
    n = np.cross(p[:, 1] - p[:, 0], p[:, 2] - p[:, 0])
    n /= np.linalg.norm(n, axis=1, keepdims=True)
    rows = b"".join(struct.pack("<12fH", *n[i], *p[i].reshape(-1), 0) for i in range(len(p)))
    Path(path).write_bytes(b"\0" * 80 + struct.pack("<I", len(p)) + rows)
    return Path(path)


def box_mesh(size=1.0, **extra) -> dict:
    """A cube for write_gltf with per-face normals (every corner its own vertex)."""
    from lighthouse.scene.geometry import face_normals

    p, f = box_triangles(size)
    n = np.repeat(face_normals(p, f), 3, axis=0)
    return {"positions": p, "normals": n, "indices": f.reshape(-1), **extra}
