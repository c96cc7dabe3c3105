"""What an STL's first bytes decide (lighthouse/scene/mesh_checks._check_stl): a binary file whose
80-byte header starts with "solid" (many exporters write their name there) is still binary, held to
its triangle count; ASCII needs "facet" too; the header is 84 bytes exactly."""

from __future__ import annotations

import struct

from lighthouse import limits
from tests.mesh_builders import box_triangles, write_stl
from tests.scene.test_mesh_file_errors import error_of


def test_a_binary_stl_whose_header_says_solid_is_held_to_its_count(tmp_path):
    data = write_stl(tmp_path / "m.stl", *box_triangles()).read_bytes()
    header = b"solid exported by a CAD tool".ljust(80, b" ")
    (tmp_path / "m.stl").write_bytes(header + data[80:300])  # 12 triangles declared, 4 there
    assert error_of(tmp_path, "m.stl").endswith(f"m.stl is truncated: 300 of its {len(data)} bytes")


def test_the_header_is_84_bytes(tmp_path):
    (tmp_path / "m.stl").write_bytes(b"\0" * 83)
    assert error_of(tmp_path, "m.stl").endswith("m.stl is truncated: 83 bytes, shorter than an STL header")
    (tmp_path / "m.stl").write_bytes(b"\0" * 80 + struct.pack("<I", 0))  # a whole header, no triangle
    assert error_of(tmp_path, "m.stl").endswith("m.stl has no faces")


def test_the_declared_count_is_held_to_the_face_budget_by_name(tmp_path):
    over = limits.MAX_MESH_FACES + 1
    (tmp_path / "m.stl").write_bytes(b"\0" * 80 + struct.pack("<I", over))
    assert error_of(tmp_path, "m.stl").endswith(
        f"mesh file {tmp_path / 'm.stl'} declares {over} faces, over the limit of {limits.MAX_MESH_FACES}"
    )
