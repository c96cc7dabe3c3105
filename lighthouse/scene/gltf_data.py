"""Where a glTF's bytes are and how many it asks for: its buffers (a GLB's binary chunk, a data: URI
or a file beside it), the buffer views inside them and the accessors (and their sparse
substitutions) inside the views, within the limits on what is allocated and copied, before
anything is; and the vertex indices, read from the bytes where they are in hand."""

from __future__ import annotations

import base64
import binascii
from urllib.parse import unquote

import numpy as np

from lighthouse import limits
from lighthouse.scene.gltf_fields import Doc, byte_size

COMPONENTS = {  # componentType: (name, bytes)
    5120: ("byte", 1), 5121: ("unsigned byte", 1), 5122: ("short", 2),
    5123: ("unsigned short", 2), 5125: ("unsigned int", 4), 5126: ("float", 4),
}  # fmt: skip
TYPES = {"SCALAR": 1, "VEC2": 2, "VEC3": 3, "VEC4": 4, "MAT2": 4, "MAT3": 9, "MAT4": 16}
UNSIGNED = (5121, 5123, 5125)


def file_uri(d: Doc, uri: str, where: str) -> None:
    """A file's name as a path can hold it (a NUL or 5000 characters fail the stat, not politely)."""
    problem = limits.string_problem(uri) or limits.string_problem(unquote(uri))
    if problem:
        raise d.error(where, problem)


def check_buffers(d: Doc, binary: bytes | None) -> list[tuple[int, bytes | str | None]]:
    """Each buffer's byteLength and its bytes where they are in hand: the GLB's binary chunk, a
    data: URI (decoded only if read), or None for a file beside it (mesh_checks checks its size)."""
    out: list[tuple[int, bytes | str | None]] = []
    for i, b in enumerate(d.items("buffers")):
        at = f"buffers[{i}]"
        length = d.integer(b, "byteLength", at, lo=1, required=True)
        uri = d.string(b, "uri", at)
        if uri is None:
            if i > 0 or binary is None:
                raise d.error(
                    f"{at}.uri",
                    "missing: only the first buffer of a GLB with a binary chunk may leave it out",
                )
            if length > len(binary):
                raise d.error(
                    f"{at}.byteLength",
                    f"{length} bytes, more than the GLB's binary chunk holds ({len(binary)})",
                )
            out.append((length, binary))
        elif uri.startswith("data:"):
            start = uri.find("base64,")  # where trimesh looks for the data
            if start < 0:
                raise d.error(f"{at}.uri", "a data: URI that is not base64")
            most = (len(uri) - start - 7) * 3 // 4
            if most < length:
                raise d.error(f"{at}.byteLength", f"{length} bytes, more than its data: URI holds ({most})")
            out.append((length, uri))
        else:
            file_uri(d, uri, f"{at}.uri")
            out.append((length, None))
    return out


def check_views(d: Doc, buffers) -> list[tuple[int, int, int, int | None]]:
    """(buffer, byteOffset, byteLength, byteStride) of each buffer view, each inside its buffer."""
    out, total = [], 0
    for i, v in enumerate(d.items("bufferViews")):
        at = f"bufferViews[{i}]"
        buffer = d.index(v, "buffer", at, "buffers", required=True)
        offset = d.integer(v, "byteOffset", at, default=0)
        length = d.integer(v, "byteLength", at, lo=1, required=True)
        ok = lambda s: type(s) is int and 4 <= s <= 252 and s % 4 == 0  # noqa: E731
        stride = d.value(v, "byteStride", at, ok, "a multiple of 4 from 4 to 252")
        d.choice(v, "target", at, (34962, 34963))
        if offset + length > buffers[buffer][0]:
            raise d.error(
                at,
                f"its bytes {offset} to {offset + length} run past the end of buffers[{buffer}] "
                f"({buffers[buffer][0]} bytes)",
            )
        total += length
        if total > limits.MAX_GLTF_VIEW_BYTES:  # trimesh copies every view out of its buffer
            raise d.error(
                f"{at}.byteLength",
                f"the buffer views copy {byte_size(total)} in all, over the limit of "
                f"{byte_size(limits.MAX_GLTF_VIEW_BYTES)}",
            )
        out.append((buffer, offset, length, stride))
    return out


def _over_budget(count: int, kind: str, comp: int, total: int) -> str:
    size = COMPONENTS[comp][1] * TYPES[kind]
    what = f"{count} {kind} elements of {COMPONENTS[comp][0]} ({size} bytes each)"
    limit = f"over the limit of {byte_size(limits.MAX_GLTF_ACCESSOR_BYTES)} for a file's accessors"
    if count * size > limits.MAX_GLTF_ACCESSOR_BYTES:
        return f"{what} need {byte_size(count * size)}, {limit}"
    return f"{what} bring the file's accessors to {byte_size(total)}, {limit}"


def check_accessors(d: Doc, views) -> list[tuple[int, str, int, int | None, int]]:
    """(componentType, type, count, bufferView, byteOffset) of each accessor, its elements inside
    its view, all of them within their limit before trimesh allocates any (an accessor without a
    view is filled with zeros: ``count: 1e9`` alone would take 12 GB)."""
    if "bufferViews" in d.doc and "accessors" not in d.doc:
        raise d.error("accessors", "missing: trimesh reads the buffer views only with the accessors")
    out, total = [], 0
    for i, a in enumerate(d.items("accessors")):
        at = f"accessors[{i}]"
        comp = d.choice(a, "componentType", at, tuple(COMPONENTS), required=True)
        kind = d.choice(a, "type", at, tuple(TYPES), required=True)
        count = d.integer(a, "count", at, lo=1, required=True)
        size = COMPONENTS[comp][1] * TYPES[kind]
        total += count * size
        if total > limits.MAX_GLTF_ACCESSOR_BYTES:
            raise d.error(f"{at}.count", _over_budget(count, kind, comp, total))
        d.boolean(a, "normalized", at)
        view = d.index(a, "bufferView", at, "bufferViews")
        offset = d.integer(a, "byteOffset", at, default=0)
        if view is not None:
            length, stride = views[view][2:]
            if stride is not None and stride < size:
                raise d.error(
                    at, f"its {size}-byte elements are longer than bufferViews[{view}].byteStride ({stride})"
                )
            need = offset + (count - 1) * (stride or size) + size
            if need > length:
                raise d.error(
                    at,
                    f"{count} elements of {size} bytes from byteOffset {offset} need {need} bytes, "
                    f"more than bufferViews[{view}] holds ({length})",
                )
        for key in ("min", "max"):
            d.numbers(a, key, at, TYPES[kind])
        _check_sparse(d, a, at, (comp, kind, count), views)
        out.append((comp, kind, count, view, offset))
    return out


def _check_sparse(d: Doc, a: dict, at: str, shape: tuple[int, str, int], views) -> None:
    """A sparse accessor's substitutions (glTF 2.0, 3.6.2.3): their count, and their indices and
    values inside their views; the indices' own values are checked where they are read
    (gltf_read.py: each below the accessor's count, strictly increasing)."""
    comp, kind, count = shape
    sparse = d.obj(a, "sparse", at)
    if sparse is None:
        return
    at = f"{at}.sparse"
    n = d.integer(sparse, "count", at, lo=1, required=True)
    if n > count:
        raise d.error(f"{at}.count", f"{n} substitutions, more than the accessor's {count} elements")
    for key in ("indices", "values"):
        part, pa = d.obj(sparse, key, at, required=True), f"{at}.{key}"
        view = d.index(part, "bufferView", pa, "bufferViews", required=True)
        offset = d.integer(part, "byteOffset", pa, default=0)
        if key == "indices":
            size = COMPONENTS[d.choice(part, "componentType", pa, UNSIGNED, required=True)][1]
        else:
            size = COMPONENTS[comp][1] * TYPES[kind]
        if offset + n * size > views[view][2]:
            raise d.error(
                pa,
                f"{n} elements of {size} bytes from byteOffset {offset} need {offset + n * size} bytes, "
                f"more than bufferViews[{view}] holds ({views[view][2]})",
            )


def _decoded(d: Doc, i: int, length: int, uri: str) -> bytes:
    try:
        data = base64.b64decode(uri[uri.find("base64,") + 7 :])  # as trimesh decodes it
    except (binascii.Error, ValueError):
        raise d.error(f"buffers[{i}].uri", "its base64 data is corrupt") from None
    if len(data) < length:
        raise d.error(
            f"buffers[{i}].byteLength", f"{length} bytes, more than its data: URI holds ({len(data)})"
        )
    return data


def check_index_values(d: Doc, prims, accessors, views, buffers) -> None:
    """Each triangle primitive's vertex indices below its vertex count, where its buffer is in hand
    (a GLB's binary chunk, a data: URI): lighthouse indexes the vertices with them. A buffer in a
    file beside a .gltf is read by trimesh alone."""
    decoded: dict[int, bytes] = {}
    for where, k, vertices in prims:
        comp, _, count, view, offset = accessors[k]
        if view is None:
            continue  # zeros
        buffer, start, _, stride = views[view]
        data = buffers[buffer][1]
        if isinstance(data, str):
            if buffer not in decoded:
                decoded[buffer] = _decoded(d, buffer, buffers[buffer][0], data)
            data = decoded[buffer]
        if data is None:
            continue
        size = COMPONENTS[comp][1]  # the checks above keep these bytes inside the buffer
        values = np.ndarray((count,), f"<u{size}", data, start + offset, (stride or size,))
        top = int(values.max())
        if top >= vertices:
            raise d.error(
                f"{where}.indices",
                f"accessors[{k}] holds the vertex index {top}, past the {vertices} vertices of POSITION",
            )
