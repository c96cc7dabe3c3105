"""Vertex colours decoded by each file format's own rule (lighthouse/scene/mesh_files.py), with
mid-tone components, which are the ones sRGB changes (0 and 1 are the same in both spaces):

- glTF's COLOR_0 is linear (glTF 2.0, 3.7.2.1), as float, normalized unsigned byte and normalized
  unsigned short alike: the scene gets the file's value, not its sRGB decoding;
- PLY's and OBJ's 8-bit vertex colours (and a PLY's face colours) are display values: the scene
  gets their sRGB decoding, srgb(128/255) = ((128/255 + 0.055) / 1.055)^2.4 = 0.2158605.

The linear values are written out here (tests/handderived/hand.py's srgb_decode, or literals).
"""

from __future__ import annotations

import base64
import json
import struct
from pathlib import Path

import numpy as np
import pytest

from lighthouse.scene import load_scene, resolve
from tests.handderived.hand import srgb_decode

FLOAT, UBYTE, USHORT, UINT = 5126, 5121, 5123, 5125
TRIANGLE = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0]], np.float32)
# The linear colours written to the glTF files: mid-grey, then two others with no 0 or 1 in the
# first component. 0.5 and 0.4 are 127.5 and 102 in 8 bits, 0.25 is 63.75.
LINEAR = np.array([[0.5, 0.5, 0.5], [0.4, 0.25, 0.75], [0.25, 0.5, 0.4]])


def colour_gltf(path: Path, colours: np.ndarray, component: int) -> Path:
    """One triangle whose COLOR_0 is ``colours`` (VEC3 or VEC4) stored as ``component``
    (normalized where an integer, as the spec requires of COLOR_0); .glb or .gltf by the suffix."""
    stored = {FLOAT: np.float32, UBYTE: np.uint8, USHORT: np.uint16}[component]
    chunks = [
        TRIANGLE.tobytes(),
        np.asarray(colours, stored).tobytes(),
        np.array([0, 1, 2], np.uint32).tobytes(),
    ]
    blob, views = b"", []
    for chunk in chunks:
        blob += b"\0" * (-len(blob) % 4)
        views.append({"buffer": 0, "byteOffset": len(blob), "byteLength": len(chunk)})
        blob += chunk
    blob += b"\0" * (-len(blob) % 4)
    colour = {"bufferView": 1, "componentType": component, "count": 3, "type": f"VEC{colours.shape[1]}"}
    if component != FLOAT:
        colour["normalized"] = True
    doc = {
        "asset": {"version": "2.0"},
        "scene": 0,
        "scenes": [{"nodes": [0]}],
        "nodes": [{"mesh": 0}],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "COLOR_0": 1}, "indices": 2}]}],
        "accessors": [
            {
                "bufferView": 0,
                "componentType": FLOAT,
                "count": 3,
                "type": "VEC3",
                "min": [0, 0, 0],
                "max": [1, 1, 0],
            },
            colour,
            {"bufferView": 2, "componentType": UINT, "count": 3, "type": "SCALAR"},
        ],
        "bufferViews": views,
        "buffers": [{"byteLength": len(blob)}],
    }
    if path.suffix == ".glb":
        text = json.dumps(doc).encode()
        text += b" " * (-len(text) % 4)
        total = 12 + 8 + len(text) + 8 + len(blob)
        path.write_bytes(
            struct.pack("<4sII", b"glTF", 2, total)
            + struct.pack("<I4s", len(text), b"JSON")
            + text
            + struct.pack("<I4s", len(blob), b"BIN\0")
            + blob
        )
    else:
        doc["buffers"][0]["uri"] = "data:application/octet-stream;base64," + base64.b64encode(blob).decode()
        path.write_text(json.dumps(doc))
    return path


def scene_colours(tmp_path: Path, name: str) -> np.ndarray:
    (tmp_path / "s.yaml").write_text(f"objects: [{{mesh: {name}}}]\nrender: {{size: [32, 32]}}\n")
    (node,) = resolve(load_scene(tmp_path / "s.yaml")).nodes
    # The vertex colours are the colour: the material under them stays white (nothing else tints).
    assert node.material.color == (1.0, 1.0, 1.0)
    return np.asarray(node.mesh.colors, np.float64)


# trimesh keeps every glTF colour in 8 bits (a float or unorm16 0.5 arrives as 128/255): measured
# 0.5/255 at most from the file's value, which is what rounding to 8 bits allows, and what this
# tolerance allows (plus float32's rounding). sRGB-decoding the same values moves 0.5 to 0.214.
GLTF_8_BITS = 0.5 / 255 + 1e-6


@pytest.mark.parametrize(
    ("name", "component", "scale"),
    [
        ("float.gltf", FLOAT, 1.0),
        ("float.glb", FLOAT, 1.0),
        ("unorm16.gltf", USHORT, 65535.0),
        ("unorm16.glb", USHORT, 65535.0),
    ],
)
def test_gltf_float_and_unorm16_colours_are_linear(tmp_path, name, component, scale):
    stored = LINEAR if component == FLOAT else np.round(LINEAR * scale)  # 0.5 as unorm16: 32768
    colour_gltf(tmp_path / name, stored, component)
    got = scene_colours(tmp_path, name)
    np.testing.assert_allclose(got, stored / scale, rtol=0, atol=GLTF_8_BITS)
    # Decoded as if sRGB, the mid-grey would be 0.214 (0.2158605 from 8 bits): far outside that.
    assert abs(got[0, 0] - 0.5) < 0.01


@pytest.mark.parametrize("name", ["unorm8.gltf", "unorm8.glb"])
def test_gltf_unorm8_colours_are_linear_exactly(tmp_path, name):
    stored = np.array([[128, 128, 128], [102, 64, 191], [64, 128, 102]])
    colour_gltf(tmp_path / name, stored, UBYTE)
    np.testing.assert_allclose(scene_colours(tmp_path, name), stored / 255, rtol=0, atol=1e-6)


def test_gltf_rgba_colours_drop_alpha_and_stay_linear(tmp_path):
    rgba = np.array([[128, 128, 128, 10], [102, 64, 191, 255], [64, 128, 102, 128]])
    colour_gltf(tmp_path / "rgba.glb", rgba, UBYTE)
    np.testing.assert_allclose(scene_colours(tmp_path, "rgba.glb"), rgba[:, :3] / 255, rtol=0, atol=1e-6)


SRGB_128 = 0.2158605  # ((128/255 + 0.055) / 1.055)^2.4, to 7 digits


PLY_HEADER = (
    "ply\nformat {fmt} 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
    "{vertex}element face 1\nproperty list uchar int vertex_indices\n{face}end_header\n"
)
RGB = "property uchar red\nproperty uchar green\nproperty uchar blue\n"
BYTES = np.array([[128, 128, 128], [102, 64, 191], [64, 128, 102]])


def test_ascii_ply_vertex_colours_are_srgb_decoded(tmp_path):
    rows = "".join(
        f"{' '.join(map(str, p))} {' '.join(map(str, c))}\n" for p, c in zip(TRIANGLE, BYTES, strict=True)
    )
    (tmp_path / "c.ply").write_text(PLY_HEADER.format(fmt="ascii", vertex=RGB, face="") + rows + "3 0 1 2\n")
    got = scene_colours(tmp_path, "c.ply")
    assert got[0].tolist() == pytest.approx([SRGB_128] * 3, abs=1e-6)
    np.testing.assert_allclose(got, srgb_decode(BYTES), rtol=0, atol=1e-6)


def test_binary_ply_rgba_vertex_colours_are_srgb_decoded(tmp_path):
    header = PLY_HEADER.format(fmt="binary_little_endian", vertex=RGB + "property uchar alpha\n", face="")
    alpha = np.array([255, 10, 128])
    body = b"".join(
        p.astype("<f4").tobytes() + bytes([*c, a]) for p, c, a in zip(TRIANGLE, BYTES, alpha, strict=True)
    )
    (tmp_path / "b.ply").write_bytes(
        header.encode() + body + bytes([3]) + np.array([0, 1, 2], "<i4").tobytes()
    )
    np.testing.assert_allclose(scene_colours(tmp_path, "b.ply"), srgb_decode(BYTES), rtol=0, atol=1e-6)


def test_ply_face_colours_are_srgb_decoded_at_every_corner(tmp_path):
    rows = "".join(" ".join(map(str, p)) + "\n" for p in TRIANGLE)
    (tmp_path / "f.ply").write_text(
        PLY_HEADER.format(fmt="ascii", vertex="", face=RGB) + rows + "3 0 1 2 128 64 191\n"
    )
    expected = np.repeat(srgb_decode(np.array([[128, 64, 191]])), 3, axis=0)
    np.testing.assert_allclose(scene_colours(tmp_path, "f.ply"), expected, rtol=0, atol=1e-6)


def test_obj_vertex_colours_are_srgb_decoded(tmp_path):
    """An OBJ's ``v x y z r g b`` colours are 0-1 numbers of 8-bit display values (trimesh keeps
    them as bytes): 0.50196 is 128/255."""
    rows = "".join(
        f"v {' '.join(map(str, p))} {' '.join(f'{c / 255:.5f}' for c in cs)}\n"
        for p, cs in zip(TRIANGLE, BYTES, strict=True)
    )
    (tmp_path / "v.obj").write_text(rows + "f 1 2 3\n")
    got = scene_colours(tmp_path, "v.obj")
    assert got[0].tolist() == pytest.approx([SRGB_128] * 3, abs=1e-6)
    np.testing.assert_allclose(got, srgb_decode(BYTES), rtol=0, atol=1e-6)
