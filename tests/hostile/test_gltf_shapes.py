"""Malformed glTF and GLB files fail as one located line naming the file and the field (exit 2),
never as an internal error, and valid ones still render: issue #22's examples run through the CLI
between two good scenes; every other check, each bound at and past its value, and a generator that
mutates valid files field by field run in-process through the scene loader."""

from __future__ import annotations

import copy
import functools
import json
import struct
import tempfile
from pathlib import Path

import pytest

from lighthouse import limits
from lighthouse.errors import SceneError
from lighthouse.scene import load_scene, resolve
from lighthouse.scene.gltf_shapes import check_shapes, parse_json
from tests.hostile.documents import REMOVED, with_value
from tests.hostile.harness import GOOD, assert_one_located_error, batch, lighthouse, within_bound
from tests.mesh_builders import box_mesh, png_bytes, quad, write_gltf

FILES = Path(__file__).parents[1] / "corpus" / "files"
SCENE = "render: {{size: [16, 16]}}\nobjects: [{{mesh: '{}'}}]\n"


def read_glb(path: Path) -> tuple[dict, bytes]:
    """A GLB's JSON and binary chunk."""
    data = path.read_bytes()
    (n,) = struct.unpack_from("<I", data, 12)
    (m,) = struct.unpack_from("<I", data, 20 + n)
    return json.loads(data[20 : 20 + n]), data[28 + n : 28 + n + m]


def glb_bytes(text: bytes, binary: bytes) -> bytes:
    """A GLB of any JSON text (well-formed or not) and a binary chunk."""
    text += b" " * (-len(text) % 4)
    binary += b"\0" * (-len(binary) % 4)
    body = (
        struct.pack("<I4s", len(text), b"JSON") + text + struct.pack("<I4s", len(binary), b"BIN\0") + binary
    )
    return b"glTF" + struct.pack("<II", 2, 12 + len(body)) + body


@functools.cache
def built() -> dict:
    """A .gltf written here with its buffer as a data: URI: a hierarchy with a matrix and each of
    translation, rotation and scale, a textured quad with a sampler, vertex colours, a camera."""
    nodes = [
        {"name": "root", "children": [1, 2, 3], "translation": [0, 0.5, 0],
         "rotation": [0, 0, 0.2588, 0.9659], "scale": [1, 2, 1]},
        {"name": "a", "mesh": 0, "matrix": [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, -1, 0, 0, 1]},
        {"name": "b", "mesh": 1, "translation": [1, 0, 0]},
        {"name": "eye", "camera": 0, "translation": [0, 0, 5]},
    ]  # fmt: skip
    material = {
        "name": "painted", "alphaMode": "OPAQUE", "doubleSided": False, "emissiveFactor": [0, 0, 0],
        "pbrMetallicRoughness": {"baseColorFactor": [0.8, 0.5, 0.2, 1], "baseColorTexture": {"index": 0},
                                 "metallicFactor": 0.1, "roughnessFactor": 0.7},
    }  # fmt: skip
    with tempfile.TemporaryDirectory() as folder:
        path = write_gltf(
            Path(folder) / "m.gltf",
            [{**quad(), "material": 0}, box_mesh(0.5, colors=[[0.2, 0.4, 0.6]] * 36)],
            nodes,
            [material],
            images=[png_bytes([200, 100, 50])],
            samplers=[{"magFilter": 9729, "minFilter": 9987, "wrapS": 33071, "wrapT": 10497}],
            textures=[{"sampler": 0, "source": 0}],
        )
        doc = json.loads(path.read_text())
    doc["cameras"] = [{"type": "perspective", "perspective": {"yfov": 0.8, "znear": 0.1, "aspectRatio": 1.5}}]
    return doc


@functools.cache
def box() -> tuple[dict, bytes]:
    return read_glb(FILES / "BoxTextured.glb")


def write(folder: Path, kind: str, doc: dict | str) -> str:
    """``doc`` (or JSON text) as ``m.glb`` with the textured box's binary chunk, or as ``m.gltf``."""
    text = doc if isinstance(doc, str) else json.dumps(doc)
    if kind == "glb":
        (folder / "m.glb").write_bytes(glb_bytes(text.encode(), box()[1]))
        return "m.glb"
    (folder / "m.gltf").write_text(text)
    return "m.gltf"


def outcome(folder: Path, name: str) -> str | None:
    """None where a scene naming the file resolves, else its error, checked to be one line located
    at the scene's mesh key; any other exception fails the test that asked."""
    scene = folder / "s.yaml"
    scene.write_text(SCENE.format(name))
    try:
        resolve(load_scene(scene))
    except SceneError as exc:
        text = str(exc)
        assert "\n" not in text and text.startswith(f"{scene}:2:"), text
        return text
    return None


mutated = with_value  # a copy of the document with one place set (or REMOVED)


def set_at(path: tuple, value):
    return lambda doc: mutated(doc, path, value)


# issue #22's examples, through the CLI: (file kind, the change to a valid file, what the line says)
CLI_CASES = {
    "a uri that is a number": ("gltf", set_at(("buffers", 0, "uri"), 5), "buffers[0].uri: expected a string, got 5"),
    "buffers a mapping": (
        "gltf", set_at(("buffers",), {"uri": "m.bin", "byteLength": 8}),
        "buffers: expected a list of objects, got an object",
    ),
    "byteLength 'big'": (
        "gltf", set_at(("buffers", 0, "byteLength"), "big"),
        "buffers[0].byteLength: expected an integer of at least 1, got 'big'",
    ),
    "images [5]": ("gltf", set_at(("images",), [5]), "images[0]: expected an object, got 5"),
    "a GLB image's bufferView 'x'": (
        "glb", set_at(("images", 0, "bufferView"), "x"), "images[0].bufferView: expected an index, got 'x'",
    ),
    "a bufferView that is a number": ("glb", set_at(("bufferViews", 0), 5), "bufferViews[0]: expected an object, got 5"),
    "baseColorFactor 'red'": (
        "glb", set_at(("materials", 0, "pbrMetallicRoughness", "baseColorFactor"), "red"),
        "materials[0].pbrMetallicRoughness.baseColorFactor: expected 4 numbers from 0 to 1, got 'red'",
    ),
    "a node matrix of 1e39s": (
        "glb", set_at(("nodes", 0, "matrix"), [1e39] * 16),
        "nodes[0].matrix[0]: expected a number within float32 (±3.4e+38), got 1e+39",
    ),
    "a node scaled to nothing (LinAlgError)": (
        "glb", set_at(("nodes", 1, "scale"), [1, 0, 1]),
        "nodes[1].scale: its world matrix through its parents is beyond float32 (its axes scaled by 0): "
        "it cannot be drawn or inverted",
    ),
    "100 000 [ (RecursionError)": ("gltf", lambda doc: "[" * 100_000, "its glTF JSON nests 100000 levels deep, over the limit of 64"),
    "a chain of 200 nodes (a minute in trimesh)": (
        "gltf", lambda doc: {**doc, "scenes": [{"nodes": [0]}], "nodes": [{"children": [i + 1]} for i in range(199)] + [{"mesh": 0}]},
        "nodes[199]: its mesh is 200 nodes deep, over the limit of 32",
    ),
    "a billion vertices": (
        "glb", set_at(("accessors", 1, "count"), 10**9),
        "accessors[1].count: 1000000000 VEC3 elements of float (12 bytes each) need 12000000000 bytes "
        "(11.2 GiB), over the limit of 1 GiB for a file's accessors",
    ),
}  # fmt: skip


@pytest.mark.parametrize("case", list(CLI_CASES), ids=list(CLI_CASES))
def test_issue_examples_are_one_located_line_and_the_batch_renders(case, tmp_path):
    kind, change, words = CLI_CASES[case]
    name = write(tmp_path, kind, change(copy.deepcopy(box()[0] if kind == "glb" else built())))
    (tmp_path / "hostile.yaml").write_text(SCENE.format(name))
    run = batch(tmp_path, "hostile.yaml")  # under the harness's 4 GiB address space
    assert_one_located_error(
        run, tmp_path, 2, f"objects[0].mesh: mesh file {name}: {words}", "hostile.yaml:2:"
    )


def check(doc: dict, binary: bytes | None = None) -> str | None:
    try:
        check_shapes(doc, "m", binary)
    except SceneError as exc:
        return str(exc).removeprefix("mesh file m: ")
    return None


B = ("meshes", 0, "primitives", 0)  # the built file's textured quad: POSITION 0, NORMAL 1, indices 3
# Each check the CLI cases do not reach: (the change to the built .gltf, the message after the file)
CASES = {
    "index past the end": (set_at((*B, "indices"), 99), "meshes[0].primitives[0].indices: 99 is not an index of accessors (it has 8)"),
    "index that is true": (set_at((*B, "material"), True), "meshes[0].primitives[0].material: expected an index, got true"),
    "componentType": (set_at(("accessors", 0, "componentType"), 5124), "accessors[0].componentType: expected one of 5120, 5121, 5122, 5123, 5125, 5126, got 5124"),
    "type": (set_at(("accessors", 0, "type"), "VEC5"), "accessors[0].type: expected one of SCALAR, VEC2, VEC3, VEC4, MAT2, MAT3, MAT4, got 'VEC5'"),
    "count 0": (set_at(("accessors", 0, "count"), 0), "accessors[0].count: expected an integer of at least 1, got 0"),
    "count 3.0": (set_at(("accessors", 0, "count"), 3.0), "accessors[0].count: expected an integer of at least 1, got 3"),
    "count missing": (set_at(("accessors", 0, "count"), REMOVED), "accessors[0].count: missing (glTF 2.0 requires it)"),
    "accessor past its view": (set_at(("accessors", 0, "byteOffset"), 4), "accessors[0]: 4 elements of 12 bytes from byteOffset 4 need 52 bytes, more than bufferViews[0] holds (48)"),
    "stride under the element": (set_at(("bufferViews", 0, "byteStride"), 8), "accessors[0]: its 12-byte elements are longer than bufferViews[0].byteStride (8)"),
    "stride not a multiple of 4": (set_at(("bufferViews", 0, "byteStride"), 14), "bufferViews[0].byteStride: expected a multiple of 4 from 4 to 252, got 14"),
    "view past its buffer": (set_at(("bufferViews", 0, "byteOffset"), 10**6), "bufferViews[0]: its bytes 1000000 to 1000048 run past the end of buffers[0]"),
    "min of the wrong length": (set_at(("accessors", 0, "min"), [0, 0]), "accessors[0].min: expected 3 numbers within float32"),
    "min NaN": (set_at(("accessors", 0, "min"), [float("nan"), 0, 0]), "accessors[0].min[0]: expected a number within float32 (±3.4e+38), got nan"),
    "no POSITION": (set_at((*B, "attributes", "POSITION"), REMOVED), "meshes[0].primitives[0].attributes: has no POSITION"),
    "POSITION of bytes": (set_at(("accessors", 0, "componentType"), 5121), "meshes[0].primitives[0].attributes.POSITION: accessors[0] is VEC3 of unsigned byte; POSITION is VEC3 of float"),
    "NORMAL of another count": (set_at((*B, "attributes", "NORMAL"), 4), "meshes[0].primitives[0].attributes.NORMAL: accessors[4] has 36 elements for the 4 vertices of POSITION"),
    "indices of floats": (set_at((*B, "indices"), 0), "meshes[0].primitives[0].indices: accessors[0] is VEC3 of float; indices are SCALAR of unsigned byte, short or int"),
    "indices not whole triangles": (set_at(("accessors", 3, "count"), 5), "meshes[0].primitives[0].indices: accessors[3] holds 5 indices, not whole triangles"),
    "mode": (set_at((*B, "mode"), 7), "meshes[0].primitives[0].mode: expected one of 0, 1, 2, 3, 4, 5, 6, got 7"),
    "primitives empty": (set_at(("meshes", 0, "primitives"), []), "meshes[0].primitives: expected a list of primitives, got a list of 0"),
    "two parents": (set_at(("nodes", 2, "children"), [1]), "nodes[2].children: nodes[1] is a child of nodes[0] already: a node has one parent"),
    "a cycle": (set_at(("nodes", 1, "children"), [0]), "nodes[0].children: they lead back to nodes[0]: a node cannot be its own ancestor"),
    "its own child": (set_at(("nodes", 0, "children"), [0, 1, 2, 3]), "nodes[0].children: they lead back to nodes[0]"),
    "a child as a root": (set_at(("scenes", 0, "nodes"), [0, 1]), "scenes[0].nodes[1]: nodes[1] is a child of nodes[0], not a root"),
    "a child listed twice": (set_at(("nodes", 0, "children"), [1, 1]), "nodes[0].children[1]: nodes[1] is listed twice"),
    "a projection matrix": (set_at(("nodes", 1, "matrix"), [1, 0, 0, 0.5, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]), "nodes[1].matrix: its last row is 0.5, 0, 0, 1, not 0, 0, 0, 1"),
    "collinear axes": (set_at(("nodes", 1, "matrix"), [1, 1, 1, 0, 1, 1, 1, 0, 1, 1, 1, 0, 0, 0, 0, 1]), "nodes[1].matrix: its world matrix through its parents is beyond float32 (its axes scaled by"),
    "a world past float32": (lambda d: mutated(mutated(d, ("nodes", 0, "scale"), [1e30] * 3), ("nodes", 1, "matrix"), [1e30, 0, 0, 0, 0, 1e30, 0, 0, 0, 0, 1e30, 0, 0, 0, 0, 1]), "nodes[1].matrix: its world matrix through its parents is beyond float32: it cannot"),
    "rotation past 1": (set_at(("nodes", 0, "rotation"), [0, 0, 2, 1]), "nodes[0].rotation[2]: expected a number from -1 to 1, got 2"),
    "scene past the end": (set_at(("scene",), 1), "scene: 1 is not an index of scenes (it has 1)"),
    "scene node past the end": (set_at(("scenes", 0, "nodes"), [9]), "scenes[0].nodes[0]: 9 is not an index of nodes (it has 4)"),
    "camera": (set_at(("cameras", 0, "perspective", "yfov"), 0), "cameras[0].perspective.yfov: expected a number greater than 0, got 0"),
    "camera yfov of 2**64": (set_at(("cameras", 0, "perspective", "yfov"), 2**64), "cameras[0].perspective.yfov: expected a number greater than 0 (an integer of more than 64 bits is not, to numpy: write it with an exponent), got 18446744073709551616"),
    "camera type": (set_at(("cameras", 0, "type"), "fisheye"), "cameras[0].type: expected one of perspective, orthographic, got 'fisheye'"),
    "camera index": (set_at(("nodes", 3, "camera"), 1), "nodes[3].camera: 1 is not an index of cameras (it has 1)"),
    "wrap": (set_at(("samplers", 0, "wrapS"), 1), "samplers[0].wrapS: expected one of 10497, 33071, 33648, got 1"),
    "texture source": (set_at(("textures", 0, "source"), 3), "textures[0].source: 3 is not an index of images (it has 1)"),
    "texture index": (set_at(("materials", 0, "pbrMetallicRoughness", "baseColorTexture", "index"), 1), "materials[0].pbrMetallicRoughness.baseColorTexture.index: 1 is not an index of textures (it has 1)"),
    "alphaMode": (set_at(("materials", 0, "alphaMode"), "opaque"), "materials[0].alphaMode: expected one of OPAQUE, MASK, BLEND, got 'opaque'"),
    "emissiveFactor": (set_at(("materials", 0, "emissiveFactor"), [0, 0, 2]), "materials[0].emissiveFactor[2]: expected a number from 0 to 1, got 2"),
    "a material's list of strings": (set_at(("materials", 0, "extras"), ["gloss"]), "materials[0].extras: expected a list of numbers, got 'gloss' in it"),
    "buffer views without accessors": (set_at(("accessors",), REMOVED), "accessors: missing: trimesh reads the buffer views only with the accessors"),
    "scenes empty": (set_at(("scenes",), []), "scenes: an empty list: glTF 2.0 wants at least one where the key is written"),
    "a name that is a number": (set_at(("materials", 0, "name"), 7), "materials[0].name: expected a string, got 7"),
    "extensions a list": (set_at(("materials", 0, "extensions"), []), "materials[0].extensions: expected an object, got a list of 0"),
    "an image with both": (set_at(("images", 0, "uri"), "a.png"), "images[0]: has both a uri and a bufferView"),
    "a file name with a NUL": (set_at(("images", 0), {"uri": "a\0.png"}), "images[0].uri: must not contain a NUL character"),
    "a file name too long": (set_at(("buffers", 0, "uri"), "a" * 5000), "buffers[0].uri: 5000 characters, over the limit of 4096"),
    "a .gltf buffer without a uri": (set_at(("buffers", 0, "uri"), REMOVED), "buffers[0].uri: missing: only the first buffer of a GLB with a binary chunk may leave it out"),
    "a data: URI not base64": (set_at(("buffers", 0, "uri"), "data:,abc"), "buffers[0].uri: a data: URI that is not base64"),
    "a data: URI too short": (set_at(("buffers", 0, "byteLength"), 10**6), "buffers[0].byteLength: 1000000 bytes, more than its data: URI holds"),
    "version 1.0": (set_at(("asset", "version"), "1.0"), "asset.version: 1.0: only glTF 2 files are read"),
    "version 'two'": (set_at(("asset", "version"), "two"), "asset.version: expected a version such as '2.0', got 'two'"),
    "extensionsUsed": (set_at(("extensionsUsed",), "KHR_x"), "extensionsUsed: expected a list of strings, got 'KHR_x'"),
    "skins a number": (set_at(("skins",), 3), "skins: expected a list of objects, got 3"),
}  # fmt: skip


@pytest.mark.parametrize("case", list(CASES), ids=list(CASES))
def test_each_check_names_the_field(case, tmp_path):
    change, words = CASES[case]
    doc = change(copy.deepcopy(built()))
    text = check(doc)
    assert text is not None and text.startswith(words) and "\n" not in text, text
    error = outcome(tmp_path, write(tmp_path, "gltf", doc))  # the same line through the loader
    assert error is not None and error.endswith(f"mesh file {tmp_path / 'm.gltf'}: {text}"), error


@pytest.mark.parametrize("suffix", [".glb", ".gltf"])
def test_a_vertex_index_past_the_vertices_is_read_from_the_buffer(suffix, tmp_path):
    """Indices are data, not JSON: read from the GLB's binary chunk or the data: URI (lighthouse
    indexes the vertices with them: an IndexError before)."""
    triangle = {"positions": [[0, 0, 0], [1, 0, 0], [0, 1, 0]], "indices": [0, 1, 2]}
    write_gltf(tmp_path / f"m{suffix}", [{**triangle, "indices": [0, 1, 3]}], [{"mesh": 0}])
    assert outcome(tmp_path, f"m{suffix}").endswith(
        f"mesh file {tmp_path / f'm{suffix}'}: meshes[0].primitives[0].indices: accessors[1] holds the vertex index 3, "
        "past the 3 vertices of POSITION"
    )
    write_gltf(tmp_path / f"m{suffix}", [triangle], [{"mesh": 0}])
    assert outcome(tmp_path, f"m{suffix}") is None


def test_json_depth_at_and_past_the_limit():
    n = limits.MAX_GLTF_JSON_DEPTH
    parse_json("[" * n + "]" * n, "m")
    with pytest.raises(SceneError, match="nests 65 levels deep, over the limit of 64"):
        parse_json("[" * (n + 1) + "]" * (n + 1), "m")


def test_brackets_and_escaped_quotes_inside_strings_are_not_structure():
    doc = {"asset": {"version": "2.0"}, "extras": ["[" * 1000 + '\\"{' * 100, "\\", "]]]"]}
    assert parse_json(json.dumps(doc), "m") == doc


def test_json_values_at_and_past_the_limit():
    n = limits.MAX_GLTF_JSON_VALUES  # counted as commas and opening brackets: n - 1 and 1 here
    assert len(parse_json("[" + "0," * (n - 1) + "0]", "m")) == n
    with pytest.raises(SceneError, match=f"holds about {n + 1} values, over the limit of {n}"):
        parse_json("[" + "0," * n + "0]", "m")


def test_malformed_json_is_still_the_callers_to_word():
    for text in ('{"asset": }', '{"asset": {"version": "2.0"', '"' + '\\"' * 1000):
        with pytest.raises(json.JSONDecodeError):
            parse_json(text, "m")
    with pytest.raises(SceneError, match="an integer of more than 4300 digits"):
        parse_json('{"asset": {"version": "2.0"}, "extras": ' + "7" * 5000 + "}", "m")


def _seconds(fn) -> float:
    import time

    best = float("inf")
    for _ in range(3):
        start = time.perf_counter()
        fn()
        best = min(best, time.perf_counter() - start)
    return best


def test_the_structure_scan_is_linear():
    """A string that never closes, full of escaped quotes: a string pattern that can fail is retried
    at every later quote (quadratic: minutes at this size); the scan takes about as long as on the
    same string closed."""
    n = 1_000_000
    hostile, closed = '"' + '\\"' * n, '"' + '\\"' * n + '"'

    def unterminated():
        with pytest.raises(json.JSONDecodeError):
            parse_json(hostile, "m")

    assert _seconds(unterminated) < 10 * _seconds(lambda: parse_json(closed, "m"))


def _bare_accessors(*counts: int) -> dict:
    """Accessors without a buffer view (trimesh fills each with zeros) of one byte an element."""
    kinds = [{"componentType": 5121, "type": "SCALAR", "count": c} for c in counts]
    return {"asset": {"version": "2.0"}, "accessors": kinds}


def test_accessor_bytes_at_and_past_the_limit():
    limit = limits.MAX_GLTF_ACCESSOR_BYTES
    assert check(_bare_accessors(limit)) is None
    assert check(_bare_accessors(limit // 2, limit // 2)) is None
    assert check(_bare_accessors(limit + 1)) == (
        f"accessors[0].count: {limit + 1} SCALAR elements of unsigned byte (1 bytes each) need "
        f"{limit + 1} bytes (1 GiB), over the limit of 1 GiB for a file's accessors"
    )
    assert check(_bare_accessors(limit // 2, limit // 2 + 1)) == (
        f"accessors[1].count: {limit // 2 + 1} SCALAR elements of unsigned byte (1 bytes each) bring the "
        f"file's accessors to {limit + 1} bytes (1 GiB), over the limit of 1 GiB for a file's accessors"
    )


def test_buffer_views_copied_at_and_past_the_limit():
    """trimesh copies every view out of its buffer: views may overlap, so their sum is bounded too.
    (The file beside the .gltf is not read here: check_shapes runs before mesh_checks looks at it.)"""
    half = limits.MAX_GLTF_VIEW_BYTES // 2

    def doc(views: int, extra: int = 0) -> dict:
        return {
            "asset": {"version": "2.0"},
            "buffers": [{"uri": "big.bin", "byteLength": half + extra}],
            "bufferViews": [{"buffer": 0, "byteLength": half + extra}] * views,
            "accessors": [],
        }

    assert check(doc(2)) is None
    assert check(doc(2, 1)) == (
        f"bufferViews[1].byteLength: the buffer views copy {2 * half + 2} bytes (1 GiB) in all, over the "
        "limit of 1 GiB"
    )


def _points(vertices: int, indices: int | None = None, mode: int = 0) -> dict:
    """One primitive of ``vertices`` zeros (points, or with ``indices`` zeros, triangles)."""
    accessors = [{"componentType": 5126, "type": "VEC3", "count": vertices}]
    primitive = {"attributes": {"POSITION": 0}, "mode": mode}
    if indices is not None:
        accessors.append({"componentType": 5121, "type": "SCALAR", "count": indices})
        primitive["indices"] = 1
    return {"asset": {"version": "2.0"}, "accessors": accessors, "meshes": [{"primitives": [primitive]}]}


def test_vertices_and_triangles_at_and_past_the_mesh_budget():
    """A glTF's meshes are held to the budget of every mesh file (limits.MAX_MESH_VERTICES, FACES)."""
    vertices, faces = limits.MAX_MESH_VERTICES, limits.MAX_MESH_FACES
    assert check(_points(vertices)) is None
    assert check(_points(vertices + 1)) == (
        f"meshes[0].primitives[0].attributes.POSITION: brings the file's vertices to {vertices + 1}, "
        f"over the limit of {vertices}"
    )
    assert check(_points(3, 3 * faces, mode=4)) is None
    assert check(_points(3, 3 * faces + 3, mode=4)) == (
        f"meshes[0].primitives[0].indices: brings the file's triangles to {faces + 1}, over the limit of {faces}"
    )


def _nodes(depth: int, meshes: int = 1) -> dict:
    """``meshes`` nodes with a mesh, each ``depth`` nodes below and including the scene's root."""
    chain = [{"children": [i + 1]} for i in range(depth - 2)]
    leaves = list(range(depth - 1, depth - 1 + meshes))
    doc = _points(3, 3, mode=4)
    doc["nodes"] = chain + [{"children": leaves}] + [{"mesh": 0}] * meshes if depth > 1 else [{"mesh": 0}]
    doc["scenes"] = [{"nodes": [0]}]
    return doc


def test_node_depth_at_and_past_the_limit():
    depth = limits.MAX_GLTF_NODE_DEPTH
    assert check(_nodes(depth)) is None
    assert (
        check(_nodes(depth + 1))
        == f"nodes[{depth}]: its mesh is {depth + 1} nodes deep, over the limit of {depth}"
    )


def test_a_deep_chain_without_meshes_is_not_refused():
    """Only the paths to meshes cost trimesh anything: a skeleton's long chain of joints is fine."""
    doc = _points(3, 3, mode=4)
    joints = [{"children": [k + 1]} for k in range(2, 501)] + [{}]  # nodes[2] to nodes[501]
    doc["nodes"] = [{"children": [1, 2]}, {"mesh": 0}, *joints]
    doc["scenes"] = [{"nodes": [0]}]
    assert check(doc) is None


def test_parts_at_and_past_the_limit():
    parts = limits.MAX_GLTF_PARTS
    assert check(_nodes(2, parts)) is None
    assert check(_nodes(2, parts + 1)) == (
        f"nodes: their meshes make {parts + 1} parts (each primitive of each node), over the limit of {parts}"
    )


@pytest.mark.parametrize(
    "name", ["BoxTextured.glb", "CesiumMilkTruck.glb", "cubevc.glb", "TestScene.gltf", "built"]
)
def test_valid_files_pass_every_check(name):
    if name == "built":
        doc, binary = built(), None
    elif name.endswith(".glb"):
        doc, binary = read_glb(FILES / name)
    else:
        doc, binary = json.loads((FILES / name).read_text()), None
    assert check(doc, binary) is None


def places(value, at: tuple = ()):
    """Every place in a JSON document, parents before children; of a list of numbers (a matrix, a
    colour), the list and its first number."""
    if isinstance(value, dict):
        items = list(value.items())
    elif isinstance(value, list):
        numbers = value and all(type(v) in (int, float) for v in value)
        items = list(enumerate(value[:1] if numbers else value))
    else:
        return
    for key, child in items:
        yield (*at, key)
        yield from places(child, (*at, key))


def variants(value) -> list[tuple[str, object]]:
    """What a field becomes: removed, a wrong type, a negative, a huge number, one past float32, an
    index past every array here; an integer one more, a string another, a list or object emptied."""
    out = [
        ("removed", REMOVED), ("a wrong type", 5 if isinstance(value, str) else "x"), ("negative", -1),
        ("huge", 2**64), ("past float32", 1e39), ("an index past the end", 10**6),
    ]  # fmt: skip
    if type(value) is int:
        out.append(("one more", value + 1))
    if isinstance(value, str):
        out.append(("another string", "x"))
    if isinstance(value, (list, dict)) and value:
        out.append(("emptied", type(value)()))
    return out


def value_at(doc, path: tuple):
    for key in path:
        doc = doc[key]
    return doc


BASES = {"BoxTextured.glb": "glb", "built.gltf": "gltf"}
# TestScene.gltf (its buffer in TestScene.bin beside it) is left out: check_shapes cannot read a
# file beside the .gltf (only mesh_checks may, under the scene's access policy), so a mutated
# layout there can still hand trimesh vertex indices past the vertices (an IndexError in
# mesh_files._part) until the loaded faces are checked there.


@pytest.mark.parametrize("base", list(BASES))
def test_every_field_mutated_renders_or_is_one_located_line(base, tmp_path):
    kind = BASES[base]
    doc = box()[0] if kind == "glb" else built()
    refused, resolved = [], []
    for path in places(doc):
        for label, new in variants(value_at(doc, path)):
            changed = mutated(doc, path, new)
            try:
                error = outcome(tmp_path, write(tmp_path, kind, changed))
            except Exception as exc:  # an internal error, or the line's shape (outcome's assertion)
                pytest.fail(f"{base}: {'.'.join(map(str, path))} {label}: {type(exc).__name__}: {exc}")
            if error is None:
                resolved.append(changed)
            else:
                refused.append(f"{'.'.join(map(str, path))} {label}: {error}")
    print(
        f"{base}: {len(refused) + len(resolved)} mutations, {len(refused)} refused, {len(resolved)} resolved"
    )
    # Every refusal is one of ours: trimesh's own failure (the loader's catch-all line) never comes.
    assert not [e for e in refused if "is not a readable" in e]
    assert len(refused) > 500 and len(resolved) > 50
    # Those that resolve render (40, spread over the fields: all 235 of both bases rendered once, in
    # 9 s, and showed nothing more), in one batch between two good scenes, printing nothing but
    # their images and the renderer's own warnings (nothing visible: a mutant moved off screen).
    folder = tmp_path / "cli"
    folder.mkdir()
    names = []
    for k, changed in enumerate(resolved[:: -(-len(resolved) // 40)]):
        mesh = write(folder, kind, changed)
        (folder / mesh).rename(folder / f"m{k}{Path(mesh).suffix}")
        (folder / f"s{k}.yaml").write_text(SCENE.format(f"m{k}{Path(mesh).suffix}"))
        names.append(f"s{k}")
    for good in ("good_a", "good_b"):
        (folder / f"{good}.yaml").write_text(GOOD)
    run = lighthouse(
        "render", "good_a.yaml", *(f"{n}.yaml" for n in names), "good_b.yaml", "-o", "out/", cwd=folder
    )
    assert run.code == 0 and all(line.startswith("warning: ") for line in run.err), run.err
    assert all((folder / "out" / f"{n}.png").is_file() for n in [*names, "good_a", "good_b"])
    assert within_bound(run, folder)


def test_indices_in_a_bin_beside_the_gltf_past_the_vertices_are_one_located_line(tmp_path):
    """check_shapes reads no file beside the .gltf (only mesh_checks may, under the access policy):
    the indices are checked where gltf_read.py reads them, before anything indexes with them (an
    IndexError before), and named as check_shapes names those it can read."""
    tri = {"positions": [[0, 0, 0], [1, 0, 0], [0, 1, 0]], "indices": [0, 1, 7]}
    write_gltf(tmp_path / "m.gltf", [tri], [{"mesh": 0}], bin_name="m.bin")
    (tmp_path / "hostile.yaml").write_text("objects: [{mesh: m.gltf}]\n")
    run = batch(tmp_path, "hostile.yaml")
    said = "meshes[0].primitives[0].indices: accessors[1] holds the vertex index 7, past the 3 vertices of POSITION"
    assert_one_located_error(run, tmp_path, 2, said, "hostile.yaml:1:18:")


def test_an_objects_scale_times_its_files_node_scale_past_float32_is_one_located_line(tmp_path):
    """Each is within float32, their product is not: it rendered nothing, with numpy's overflow
    warnings on stderr and exit 0."""
    tri = {"positions": [[0, 0, 0], [1, 0, 0], [0, 1, 0]], "indices": [0, 1, 2]}
    write_gltf(tmp_path / "m.glb", [tri], [{"mesh": 0, "scale": [1e20, 1e20, 1e20]}])
    (tmp_path / "hostile.yaml").write_text("objects: [{mesh: m.glb, scale: 1e20}]\n")
    run = batch(tmp_path, "hostile.yaml")
    line = assert_one_located_error(
        run, tmp_path, 2, "times its mesh file's own transforms is beyond float32"
    )
    assert line.startswith("error: hostile.yaml:1:") and " objects[0].scale: " in line, line
    assert not [e for e in run.err if "RuntimeWarning" in e]
