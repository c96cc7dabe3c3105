"""Textures inside a glTF file are checked against the image pixel budget from their headers,
before trimesh decodes them (a few bytes can claim 100 000 x 100 000 pixels)."""

from __future__ import annotations

import json
import struct

import pytest

from lighthouse import limits
from lighthouse.errors import SceneError
from lighthouse.scene import resolve, scene_from_text
from tests.hostile.test_files import png_header

TRIANGLE = struct.pack("<9f", 0, 0, 0, 1, 0, 0, 0, 1, 0)


def glb(path, image: bytes) -> None:
    """A one-triangle GLB with ``image`` in its binary chunk as the base colour texture."""
    binary = TRIANGLE + image + b"\0" * (-len(TRIANGLE + image) % 4)
    doc = {
        "asset": {"version": "2.0"},
        "buffers": [{"byteLength": len(binary)}],
        "bufferViews": [
            {"buffer": 0, "byteOffset": 0, "byteLength": len(TRIANGLE)},
            {"buffer": 0, "byteOffset": len(TRIANGLE), "byteLength": len(image)},
        ],
        "accessors": [
            {
                "bufferView": 0,
                "componentType": 5126,
                "count": 3,
                "type": "VEC3",
                "min": [0, 0, 0],
                "max": [1, 1, 0],
            }
        ],
        "images": [{"bufferView": 1, "mimeType": "image/png", "name": "huge"}],
        "textures": [{"source": 0}],
        "materials": [{"pbrMetallicRoughness": {"baseColorTexture": {"index": 0}}}],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "material": 0}]}],
        "nodes": [{"mesh": 0}],
        "scenes": [{"nodes": [0]}],
    }
    text = json.dumps(doc).encode()
    text += b" " * (-len(text) % 4)
    body = (
        struct.pack("<I4s", len(text), b"JSON") + text + struct.pack("<I4s", len(binary), b"BIN\0") + binary
    )
    path.write_bytes(b"glTF" + struct.pack("<II", 2, 12 + len(body)) + body)


@pytest.mark.parametrize("side", [int(limits.MAX_IMAGE_PIXELS**0.5) + 1, 100_000])
def test_an_embedded_texture_past_the_budget_is_refused_from_its_header(tmp_path, side, monkeypatch):
    from PIL import Image

    png = tmp_path / "huge.png"
    png_header(png, side, side)
    glb(tmp_path / "part.glb", png.read_bytes())
    decoded = []  # from the header: no pixel is decoded (counted, not timed)
    real_load = Image.Image.load
    monkeypatch.setattr(Image.Image, "load", lambda self: decoded.append(self.size) or real_load(self))
    with pytest.raises(SceneError) as exc:
        resolve(scene_from_text("objects: [{mesh: part.glb}]", str(tmp_path / "s.yaml")))
    assert decoded == []
    text = str(exc.value)
    assert text.startswith(f"{tmp_path / 's.yaml'}:1:18: objects[0].mesh: mesh file ") and "its texture 'huge' is" in text, (
        text
    )
    assert "over the limit" in text and (
        f"{side}x{side}" in text or side == 100_000
    )  # Pillow names no size there


def test_an_embedded_texture_at_the_budget_passes_the_check(tmp_path):
    """8192 x 8192 exactly is within the budget: the check lets it through (the claimed pixels
    never come, so what fails after is the decoding, worded by the loader path, not the budget)."""
    from lighthouse.scene.access import ReadAccess
    from lighthouse.scene.mesh_checks import check_mesh_file

    side = int(limits.MAX_IMAGE_PIXELS**0.5)
    png = tmp_path / "edge.png"
    png_header(png, side, side)
    glb(tmp_path / "part.glb", png.read_bytes())
    access = ReadAccess.for_scene(tmp_path / "s.yaml")
    check_mesh_file(tmp_path / "part.glb", "part.glb", access)  # no SceneError
