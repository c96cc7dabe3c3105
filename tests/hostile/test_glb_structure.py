"""A GLB's container at its edges, each failure its own sentence: a header and an empty JSON
chunk (20 bytes), a first chunk of another kind, a JSON chunk longer than the file, a JSON chunk
that ends the file (no binary chunk), an empty binary chunk; and a .gltf's JSON cut short between
values, or valid JSON that is not glTF. Every message names the mesh file."""

from __future__ import annotations

import base64
import json
import struct

import pytest

from lighthouse.errors import SceneError
from lighthouse.scene import resolve, scene_from_text
from tests.mesh_builders import TRIANGLE_BYTES as TRIANGLE
from tests.mesh_builders import triangle_accessor


def glb(
    chunks: list[tuple[bytes, bytes]], total: int | None = None, lengths: dict[int, int] | None = None
) -> bytes:
    """A GLB of (kind, data) chunks; ``lengths`` overrides chunk k's stated length."""
    body = b"".join(
        struct.pack("<I4s", (lengths or {}).get(k, len(c)), kind) + c for k, (kind, c) in enumerate(chunks)
    )
    return b"glTF" + struct.pack("<II", 2, total or 12 + len(body)) + body


def triangle_doc(buffer: dict) -> dict:
    return {
        "asset": {"version": "2.0"},
        "buffers": [buffer],
        "bufferViews": [{"buffer": 0, "byteLength": 36}],
        "accessors": [triangle_accessor(0)],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}],
        "nodes": [{"mesh": 0, "name": "tri"}],
        "scenes": [{"nodes": [0]}],
    }


EMBEDDED = {
    "byteLength": 36,
    "uri": "data:application/octet-stream;base64," + base64.b64encode(TRIANGLE).decode(),
}


def load(tmp_path, name: str, data: bytes | str):
    path = tmp_path / name
    path.write_bytes(data) if isinstance(data, bytes) else path.write_text(data)
    return resolve(scene_from_text(f"objects: [{{mesh: {name}}}]", str(tmp_path / "s.yaml")))


def refused(tmp_path, name: str, data: bytes | str) -> str:
    with pytest.raises(SceneError) as exc:
        load(tmp_path, name, data)
    text = str(exc.value)
    prefix = f"{tmp_path / 's.yaml'}:1:18: objects[0].mesh: mesh file {tmp_path / name}"
    assert text.startswith(prefix) and "\n" not in text, text
    return text[len(prefix) :]


def test_a_header_and_an_empty_json_chunk_is_a_glb_whose_json_ends_early(tmp_path):
    data = glb([(b"JSON", b"")])
    assert len(data) == 20  # the smallest file that has a first chunk's header
    assert refused(tmp_path, "m.glb", data) == " is truncated: its glTF JSON ends early"
    assert refused(tmp_path, "m.glb", data[:19]) == " is not a GLB file (no binary glTF header)"


def test_a_first_chunk_that_is_not_json_is_refused_even_if_it_holds_json(tmp_path):
    text = json.dumps(triangle_doc(EMBEDDED)).encode()
    assert refused(tmp_path, "m.glb", glb([(b"BIN\0", text)])) == (
        " is corrupt: its first GLB chunk is not the glTF JSON"
    )


def test_a_json_chunk_longer_than_the_file_is_corrupt(tmp_path):
    """The header's total length is honest; the chunk's own length claims 100 bytes more."""
    text = json.dumps(triangle_doc(EMBEDDED)).encode()
    data = glb([(b"JSON", text)], lengths={0: len(text) + 100})
    assert refused(tmp_path, "m.glb", data) == " is corrupt: its first GLB chunk is not the glTF JSON"


def test_a_json_chunk_that_ends_the_file_is_a_whole_glb(tmp_path):
    """No binary chunk: the buffer is a data: URI. The chunk ends exactly at the file's end."""
    text = json.dumps(triangle_doc(EMBEDDED)).encode()
    scene = load(tmp_path, "m.glb", glb([(b"JSON", text + b" " * (-len(text) % 4))]))
    [node] = scene.nodes
    assert node.mesh.positions.tolist() == [[0, 0, 0], [1, 0, 0], [0, 1, 0]]


def test_an_empty_binary_chunk_holds_no_bytes_of_the_buffer(tmp_path):
    """An empty BIN chunk is there, and holds 0 of the 36 bytes (not "no binary chunk")."""
    text = json.dumps(triangle_doc({"byteLength": 36})).encode()
    data = glb([(b"JSON", text + b" " * (-len(text) % 4)), (b"BIN\0", b"")])
    assert refused(tmp_path, "m.glb", data) == (
        ": buffers[0].byteLength: 36 bytes, more than the GLB's binary chunk holds (0)"
    )


def test_malformed_json_in_a_glb_names_the_file(tmp_path):
    assert refused(tmp_path, "m.glb", glb([(b"JSON", b'{"asset" 1}')])) == (
        " is corrupt: malformed glTF JSON at line 1, column 10"
    )


def test_a_name_that_is_not_utf8_does_not_stop_the_file(tmp_path):
    """glTF's JSON is UTF-8; a stray byte in a name is read as U+FFFD, as a viewer shows it."""
    text = json.dumps(triangle_doc(EMBEDDED)).encode().replace(b'"tri"', b'"tr\xffi"')
    [node] = load(tmp_path, "m.glb", glb([(b"JSON", text + b" " * (-len(text) % 4))])).nodes
    assert node.mesh.positions.shape == (3, 3)


def test_json_cut_between_values_ends_early(tmp_path):
    """Cut after a comma, outside any string: the parser stops at the very end of the text."""
    assert (
        refused(tmp_path, "m.gltf", '{"asset": {"version": "2.0"},')
        == " is truncated: its glTF JSON ends early"
    )


def test_json_that_is_not_gltf(tmp_path):
    assert refused(tmp_path, "m.gltf", '{"scenes": []}') == " is not glTF (its JSON has no 'asset')"
    assert refused(tmp_path, "m.gltf", "[1, 2]") == " is not glTF (its JSON has no 'asset')"


def test_json_nested_past_the_limit_names_the_file(tmp_path):
    text = '{"asset": {"version": "2.0"}, "extras": ' + "[" * 70 + "]" * 70 + "}"
    assert refused(tmp_path, "m.gltf", text) == ": its glTF JSON nests 71 levels deep, over the limit of 64"


def test_a_second_chunk_of_another_kind_is_not_the_binary_chunk(tmp_path):
    """glTF 2.0 (4.4.3): readers ignore chunks of unknown types, so its bytes are no buffer's."""
    text = json.dumps(triangle_doc({"byteLength": 36})).encode()
    data = glb([(b"JSON", text + b" " * (-len(text) % 4)), (b"XTRA", TRIANGLE)])
    assert refused(tmp_path, "m.glb", data) == (
        ": buffers[0].uri: missing: only the first buffer of a GLB with a binary chunk may leave it out"
    )
