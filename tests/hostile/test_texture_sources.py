"""A glTF image can be in any of four places: a buffer view of the GLB's binary chunk, a buffer view
of a buffer that is a data: URI or a file beside, its own data: URI, or a file beside. The pixel
budget is checked from the header wherever it is, and the message names the image as its file
does (its name, else its file's URI unquoted, else its index: never an embedded URI's bytes).

Before, only the GLB's images were checked: one in a .gltf's buffer was sent to the decoder,
which said only "not a readable image" and drew without it."""

from __future__ import annotations

import base64
import json
import struct

import pytest

from lighthouse.errors import SceneError
from lighthouse.scene import resolve, scene_from_text
from tests.hostile.test_files import png_header
from tests.mesh_builders import TRIANGLE_BYTES as TRIANGLE
from tests.mesh_builders import triangle_accessor

SIDE = 9000  # 81 Mpx: over the 67 Mpx budget, under twice it (where Pillow itself would refuse)
TOO_LARGE = f"is too large: {SIDE}x{SIDE} is {SIDE * SIDE} pixels, over the limit of 67108864 (8192x8192)"


def huge_png(tmp_path) -> bytes:
    png_header(tmp_path / "h.png", SIDE, SIDE)
    return (tmp_path / "h.png").read_bytes()


def document(images: list[dict], views: list[dict], buffers: list[dict]) -> dict:
    """One triangle (accessor 0 on the last view) whose material's texture is the last image."""
    k = len(images) - 1
    return {
        "asset": {"version": "2.0"},
        "buffers": buffers,
        "bufferViews": views,
        "accessors": [triangle_accessor(len(views) - 1)],
        "images": images,
        "textures": [{"source": k}],
        "materials": [{"pbrMetallicRoughness": {"baseColorTexture": {"index": 0}}}],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "material": 0}]}],
        "nodes": [{"mesh": 0}],
        "scenes": [{"nodes": [0]}],
    }


def glb_bytes(doc: dict, binary: bytes) -> bytes:
    text = json.dumps(doc).encode()
    text += b" " * (-len(text) % 4)
    binary += b"\0" * (-len(binary) % 4)
    body = (
        struct.pack("<I4s", len(text), b"JSON") + text + struct.pack("<I4s", len(binary), b"BIN\0") + binary
    )
    return b"glTF" + struct.pack("<II", 2, 12 + len(body)) + body


def refused(tmp_path, mesh: str) -> str:
    with pytest.raises(SceneError) as exc:
        resolve(scene_from_text(f"objects: [{{mesh: '{mesh}'}}]", str(tmp_path / "s.yaml")))
    text = str(exc.value)
    prefix = f"{tmp_path / 's.yaml'}:1:18: objects[0].mesh: mesh file {tmp_path / mesh}: "
    assert text.startswith(prefix) and "\n" not in text, text
    return text[len(prefix) :]


def test_an_image_first_in_a_glb_buffer_its_view_without_an_offset(tmp_path):
    """The view's byteOffset left out (glTF's default, 0): the header is read from byte 0."""
    png = huge_png(tmp_path)
    pad = b"\0" * (-len(png) % 4)
    views = [
        {"buffer": 0, "byteLength": len(png)},
        {"buffer": 0, "byteOffset": len(png + pad), "byteLength": 36},
    ]
    doc = document([{"bufferView": 0, "mimeType": "image/png"}], views, [{"byteLength": len(png + pad) + 36}])
    (tmp_path / "m.glb").write_bytes(glb_bytes(doc, png + pad + TRIANGLE))
    assert refused(tmp_path, "m.glb") == f"its texture 'images[0]' {TOO_LARGE}"


@pytest.mark.parametrize("buffer", ["data", "file"])
def test_an_image_in_a_view_of_a_gltf_buffer(tmp_path, buffer):
    png = huge_png(tmp_path)
    pad = b"\0" * (-len(png) % 4)
    blob = TRIANGLE + png + pad
    uri = (
        "data:application/octet-stream;base64," + base64.b64encode(blob).decode()
        if buffer == "data"
        else "b.bin"
    )
    if buffer == "file":
        (tmp_path / "b.bin").write_bytes(blob)
    views = [{"buffer": 0, "byteOffset": 36, "byteLength": len(png)}, {"buffer": 0, "byteLength": 36}]
    doc = document([{"bufferView": 0, "name": "the paint"}], views, [{"byteLength": len(blob), "uri": uri}])
    (tmp_path / "m.gltf").write_text(json.dumps(doc))
    assert refused(tmp_path, "m.gltf") == f"its texture 'the paint' {TOO_LARGE}"


def gltf_with_images(tmp_path, images: list[dict]) -> None:
    uri = "data:application/octet-stream;base64," + base64.b64encode(TRIANGLE).decode()
    doc = document(images, [{"buffer": 0, "byteLength": 36}], [{"byteLength": 36, "uri": uri}])
    (tmp_path / "m.gltf").write_text(json.dumps(doc))


def test_an_embedded_image_is_named_by_its_index_not_its_bytes(tmp_path):
    uri = "data:image/png;base64," + base64.b64encode(huge_png(tmp_path)).decode()
    gltf_with_images(tmp_path, [{"uri": uri}])
    assert refused(tmp_path, "m.gltf") == f"its texture 'images[0]' {TOO_LARGE}"


def test_an_image_file_beside_is_named_by_its_uri_unquoted(tmp_path):
    """A comma in a file's name does not make its URI a data: URI; %20 is a space."""
    (tmp_path / "big, old paint.png").write_bytes(huge_png(tmp_path))
    gltf_with_images(tmp_path, [{"uri": "big,%20old%20paint.png"}])
    assert refused(tmp_path, "m.gltf") == f"its texture 'big, old paint.png' {TOO_LARGE}"


def test_every_image_is_checked_past_an_empty_one(tmp_path):
    """An empty data: URI has nothing to decode: the checks go on to the next image."""
    uri = "data:image/png;base64," + base64.b64encode(huge_png(tmp_path)).decode()
    gltf_with_images(tmp_path, [{"uri": "data:image/png;base64,"}, {"uri": uri, "name": "second"}])
    assert refused(tmp_path, "m.gltf") == f"its texture 'second' {TOO_LARGE}"
