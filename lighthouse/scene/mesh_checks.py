"""What a mesh file names and how it is cut, checked before trimesh reads it, so that every failure
is a sentence about the file (a truncated GLB, a glTF without its .bin) rather than the loader's own
text (``Expecting ',' delimiter``, a bare ``TestScene.bin``). A missing material library or texture
is a warning instead: the file is drawn without it.

A glTF is then read by gltf_read.py, from the document and bytes kept here; the other formats by
trimesh.
"""

from __future__ import annotations

import json
import struct
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING
from urllib.parse import unquote

from lighthouse import limits
from lighthouse.errors import SceneError
from lighthouse.scene.access import ReadAccess
from lighthouse.scene.mesh_headers import check_counts, check_obj_cost, check_off, check_ply

if TYPE_CHECKING:
    from lighthouse.scene.gltf_read import GltfFile


@dataclass
class FileFacts:
    """What the checks learnt: the files read beside the mesh, and a glTF's document and bytes."""

    shown: str  # the mesh file as messages name it
    files: list[Path] = field(default_factory=list)  # the missing ones too (watch sees them arrive)
    gltf: GltfFile | None = None  # a glTF's document and bytes, for gltf_read
    textures: dict[str, Path] = field(default_factory=dict)  # OBJ: map_Kd by material (trimesh
    # reads no map options such as -s, and drops such a texture)
    # A material library or texture the file names that is not there: drawn without it, as every
    # viewer does, each one a warning (--strict: an error), not a failure.
    missing: list[str] = field(default_factory=list)
    library_missing: bool = False  # OBJ: a library is missing; its materials are the object's
    defined: set[str] = field(default_factory=set)  # OBJ: the materials the libraries read define


def _truncated(shown: str, have: int, want: int) -> SceneError:
    return SceneError(f"mesh file {shown} is truncated: {have} of its {want} bytes")


def _glb_json(data: bytes, shown: str) -> dict:
    if len(data) < 20 or data[:4] != b"glTF":
        raise SceneError(f"mesh file {shown} is not a GLB file (no binary glTF header)")
    length = struct.unpack_from("<I", data, 8)[0]
    if len(data) < length:
        raise _truncated(shown, len(data), length)
    chunk, kind = struct.unpack_from("<I4s", data, 12)
    if kind != b"JSON" or 20 + chunk > len(data):
        raise SceneError(f"mesh file {shown} is corrupt: its first GLB chunk is not the glTF JSON")
    return _json(data[20 : 20 + chunk].decode("utf-8", "replace"), shown)


def _glb_binary(data: bytes) -> bytes | None:
    """The GLB's second chunk (BIN), or None where it has none."""
    (json_length,) = struct.unpack_from("<I", data, 12)
    at = 20 + json_length
    if len(data) < at + 8:
        return None
    length, kind = struct.unpack_from("<I4s", data, at)
    return data[at + 8 : at + 8 + length] if kind == b"BIN\x00" else None


def _json(text: str, shown: str) -> dict:
    from lighthouse.scene.gltf_shapes import parse_json

    try:
        doc = parse_json(text, shown)
    except json.JSONDecodeError as exc:
        # Cut short: the parser ran into the end, or into it inside a string that never closes.
        if exc.pos >= len(text.rstrip(" \t\r\n\x00")) or exc.msg.startswith("Unterminated string"):
            raise SceneError(f"mesh file {shown} is truncated: its glTF JSON ends early") from None
        raise SceneError(
            f"mesh file {shown} is corrupt: malformed glTF JSON at line {exc.lineno}, column {exc.colno}"
        ) from None
    if not isinstance(doc, dict) or "asset" not in doc:
        raise SceneError(f"mesh file {shown} is not glTF (its JSON has no 'asset')")
    return doc


def _check_textures(doc: dict, binary: bytes | None, beside: dict[str, Path], shown: str) -> GltfFile:
    """Each texture's size from its header, against the pixel budget, before anything decodes it
    (trimesh decodes every image of the file while loading)."""
    import io

    from PIL import Image, UnidentifiedImageError

    from lighthouse.scene.gltf_read import GltfFile, image_name

    file = GltfFile(doc, binary, beside, shown)
    for k in range(len(doc.get("images") or [])):
        data = file.image_bytes(k)  # the buffers' bytes are checked (check_shapes); a data: URI's
        if not data:  # a missing file (warned of), or an empty data: URI: nothing to decode
            continue
        try:
            with Image.open(io.BytesIO(data)) as im:  # the header only: no pixel is decoded
                problem = limits.pixels_problem(*im.size)
        except Image.DecompressionBombError:  # past twice Pillow's own bound: it will not say the size
            problem = f"over the limit of {limits.MAX_IMAGE_PIXELS} pixels"
        except (UnidentifiedImageError, OSError, ValueError):
            problem = None  # not an image Pillow knows: the reader warns of it and draws without
        if problem:
            raise SceneError(f"mesh file {shown}: its texture '{image_name(doc, k)}' is too large: {problem}")
    return file  # the reader's: a buffer read here is not read again


def _check_gltf(
    doc: dict, access: ReadAccess, shown: str, facts: FileFacts, binary: bytes | None = None
) -> None:
    from lighthouse.scene.gltf_shapes import check_shapes

    check_shapes(doc, shown, binary)  # every field below is then of the schema's type and in range
    beside: dict[str, Path] = {}
    for kind, items in (("buffer", doc.get("buffers") or []), ("texture", doc.get("images") or [])):
        for item in items:
            uri = item.get("uri")
            if uri is None or uri.startswith("data:"):
                continue  # in the GLB's binary chunk, or embedded
            # The policy first: a file outside the roots is not looked at, so no fact about it is told.
            path = access.path(unquote(uri), f"mesh file {shown}: its {kind}")
            if not path.is_file() and kind == "texture":
                facts.missing.append(
                    f"mesh file {shown}: the texture '{unquote(uri)}' it names is missing; "
                    "its material is drawn without it"
                )
                facts.files.append(path)  # watched: its arrival reloads the file
                continue
            if not path.is_file():  # the geometry itself: nothing can be drawn without it
                raise SceneError(f"mesh file {shown}: the {kind} '{unquote(uri)}' it names is missing")
            size = limits.check_regular_file(
                path, f"the {kind} of mesh file {shown}", limits.MAX_MESH_FILE_BYTES
            )
            facts.files.append(path)
            beside[uri] = path
            want = item.get("byteLength", 0)
            if kind == "buffer" and size < want:
                raise SceneError(
                    f"mesh file {shown}: its buffer '{unquote(uri)}' is truncated: {size} of its {want} bytes"
                )
    facts.gltf = _check_textures(doc, binary, beside, shown)


def _obj_names(line: str, keyword: str) -> list[str]:
    """The file names after an OBJ/MTL keyword: the whole rest of the line (names may hold spaces),
    less map options such as ``-s 1 1 1``."""
    rest = line[len(keyword) :].strip()
    while rest.startswith("-"):
        parts = rest.split()
        arity = {"-bm": 1, "-blendu": 1, "-blendv": 1, "-clamp": 1, "-mm": 2, "-o": 3, "-s": 3, "-t": 3}
        rest = " ".join(parts[1 + arity.get(parts[0], 1) :])
    return [rest] if rest else []


def _beside(access: ReadAccess, name: str, what: str) -> Path | None:
    """The file an OBJ or MTL names, held to the access policy, or None where none is there."""
    path = access.path(name, what)
    try:
        return path if path.is_file() else None
    except (OSError, ValueError):
        return None


def _check_obj(path: Path, shown: str, facts: FileFacts, access: ReadAccess) -> None:
    text = path.read_text(encoding="utf-8", errors="replace")
    for line in text.splitlines():
        if not line.startswith("mtllib"):
            continue
        names = _obj_names(line, "mtllib")
        pieces = names[0].split() if names else []
        what = f"mesh file {shown}: its material library"
        several = names and len(pieces) > 1 and _beside(access, names[0], what) is None
        if several and any(_beside(access, n, what) for n in pieces):
            names = pieces  # several libraries on one line (else one name with spaces)
        for name in names:
            lib = _beside(access, name, what)
            if lib is None:
                facts.missing.append(
                    f"mesh file {shown}: the material library '{name}' it names is missing; "
                    "its materials are drawn as the object's material"
                )
                facts.library_missing = True
                facts.files.append(access.path(name, what))  # watched: its arrival reloads the file
                continue
            limits.check_regular_file(
                lib, f"the material library of mesh file {shown}", limits.MAX_MESH_FILE_BYTES
            )
            facts.files.append(lib)
            _check_library(lib, name, facts, access.at(lib.parent))


def _check_library(lib: Path, name: str, facts: FileFacts, access: ReadAccess) -> None:
    """An MTL's materials and the textures its map_Kd lines name (relative to the MTL's folder)."""
    shown, material = facts.shown, ""
    for mline in lib.read_text(encoding="utf-8", errors="replace").splitlines():
        mline = mline.strip()
        if mline.startswith("newmtl"):
            material = mline[len("newmtl") :].strip()
            facts.defined.add(material)
        if not mline.startswith("map_Kd"):
            continue
        for tex in _obj_names(mline, "map_Kd"):
            what = f"mesh file {shown}: its texture"
            tpath = _beside(access, tex.replace("\\", "/"), what)
            if tpath is None:
                facts.missing.append(
                    f"mesh file {shown}: the texture '{tex}' (map_Kd in {name}) is missing; "
                    f"material '{material}' is drawn without it"
                )
                facts.files.append(access.path(tex.replace("\\", "/"), what))  # watched, as above
                continue
            facts.files.append(tpath)
            facts.textures[material] = tpath


def _check_stl(path: Path, shown: str) -> None:
    """Its header and size alone (the body is trimesh's to read)."""
    size = path.stat().st_size
    with open(path, "rb") as f:
        data = f.read(4096)
    if data[:1024].lstrip().startswith(b"solid") and b"facet" in data:
        return  # ASCII STL
    if size < 84:
        raise SceneError(f"mesh file {shown} is truncated: {size} bytes, shorter than an STL header")
    count = struct.unpack_from("<I", data, 80)[0]
    check_counts(shown, 0, count)  # its vertices are its corners, unshared: the faces bound them
    if size < 84 + 50 * count:
        raise _truncated(shown, size, 84 + 50 * count)


def check_mesh_file(path: Path, shown: str, access: ReadAccess) -> FileFacts:
    """Raise SceneError (without location) for what would make trimesh fail or drop data silently;
    every file it names is held to ``access`` (relative to the mesh file's folder)."""
    facts = FileFacts(shown)
    access = access.at(path.parent)
    suffix = path.suffix.lower()
    if suffix == ".glb":
        data = path.read_bytes()
        doc = _glb_json(data, shown)
        _check_gltf(doc, access, shown, facts, _glb_binary(data))
    elif suffix == ".gltf":
        doc = _json(path.read_text(encoding="utf-8", errors="replace"), shown)
        _check_gltf(doc, access, shown, facts)
    elif suffix == ".obj":
        check_obj_cost(path, shown)
        _check_obj(path, shown, facts, access)
    elif suffix == ".ply":
        check_ply(path, shown)
    elif suffix == ".off":
        check_off(path, shown)
    elif suffix == ".stl":
        _check_stl(path, shown)
    return facts
