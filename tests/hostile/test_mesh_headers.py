"""PLY, OFF and OBJ files whose own text says more (or other) than they hold, and OBJs that would
cost trimesh more than their size: each refused from its text before trimesh reads it, as one
located line naming the file, between two good scenes that still render (tests/hostile/harness.py),
and each bound of lighthouse/limits.py at its value and just past it. Before these checks a PLY
face naming a vertex past the count was an IndexError (exit 1), a PLY declaring 999 999 999 faces
and holding one rendered silently, and an OBJ of 20 000 one-face materials took 126 s."""

from __future__ import annotations

import struct
import time

import pytest

from lighthouse import limits
from lighthouse.errors import SceneError
from lighthouse.scene import resolve
from lighthouse.scene.load import load_scene
from lighthouse.scene.mesh_headers import check_obj_cost, check_off, check_ply
from tests.hostile.harness import assert_one_located_error, batch, within_bound

TRIANGLE = [(0.0, 0.0, 0.0), (1.0, 0.0, 0.0), (0.0, 1.0, 0.0)]
WHERE = "s.yaml:1:18: objects[0].mesh: mesh file "


def ply(path, faces, vertices=TRIANGLE, *, binary=False, declared=None, tail=b"", header_pad=0):
    """A PLY of ``vertices`` and ``faces`` (corner lists); ``declared`` (vertices, faces) overrides
    the header's counts, ``tail`` is appended to the body, ``header_pad`` comment bytes added."""
    nv, nf = declared or (len(vertices), len(faces))
    fmt = "binary_little_endian" if binary else "ascii"
    comment = f"comment {'x' * (header_pad - 9)}\n" if header_pad else ""
    head = (
        f"ply\nformat {fmt} 1.0\n{comment}element vertex {nv}\nproperty float x\nproperty float y\n"
        f"property float z\nelement face {nf}\nproperty list uchar int vertex_indices\nend_header\n"
    ).encode()
    if binary:
        body = b"".join(struct.pack("<3f", *v) for v in vertices)
        body += b"".join(struct.pack(f"<B{len(f)}i", len(f), *f) for f in faces)
    else:
        body = "".join(f"{x:g} {y:g} {z:g}\n" for x, y, z in vertices).encode()
        body += "".join(" ".join(map(str, (len(f), *f))) + "\n" for f in faces).encode()
    path.write_bytes(head + body + tail)
    return path


def refused(tmp_path, mesh: str, fragment: str) -> str:
    """The batch good, ``mesh``, good: exit 2 and one located line naming the file."""
    (tmp_path / "s.yaml").write_text(f"objects: [{{mesh: {mesh}}}]\n")
    return assert_one_located_error(batch(tmp_path, "s.yaml"), tmp_path, 2, fragment, WHERE + mesh)


BINARY = pytest.mark.parametrize("binary", [False, True], ids=["ascii", "binary"])


@BINARY
def test_a_ply_declaring_a_billion_faces_and_holding_one(tmp_path, binary):
    ply(tmp_path / "m.ply", [(0, 1, 2)], binary=binary, declared=(3, 999_999_999))
    refused(tmp_path, "m.ply", f"declares 999999999 faces, over the limit of {limits.MAX_MESH_FACES}")


@BINARY
def test_a_truncated_ply_within_the_budget(tmp_path, binary):
    ply(tmp_path / "m.ply", [(0, 1, 2)], binary=binary, declared=(3, 5))
    held = "4 of the 8 rows" if not binary else "49 of the 101 bytes"  # 3 x 12 + 13 of 3 x 12 + 5 x 13
    refused(
        tmp_path,
        "m.ply",
        f"is truncated: its body holds {held} its PLY header declares (3 vertices, 5 faces)",
    )


@BINARY
def test_a_ply_holding_more_than_its_header_declares(tmp_path, binary):
    ply(tmp_path / "m.ply", [(0, 1, 2), (0, 2, 1)], binary=binary, declared=(3, 1))
    more = "is 62 bytes, 13 more than the 49 bytes" if binary else "holds more than the 4 rows"
    refused(tmp_path, "m.ply", f"is corrupt: its body {more} its PLY header declares (3 vertices, 1 face)")


@BINARY
@pytest.mark.parametrize("corner", [3, 7, -1])
def test_a_face_naming_a_vertex_the_file_does_not_have(tmp_path, binary, corner):
    # Before: IndexError (an internal error, exit 1), for a negative corner too (4294967295 as uint).
    ply(tmp_path / "m.ply", [(0, 1, 2), (0, corner, 2)], binary=binary)
    refused(tmp_path, "m.ply", f"its PLY face 1 names vertex {corner}, and it has 3 vertices (0 to 2)")


def test_binary_lists_of_two_lengths_are_refused_not_misread(tmp_path):
    # trimesh reads every list at the first row's length: a quad after a triangle shifts every row.
    ply(tmp_path / "m.ply", [(0, 1, 2), (0, 1, 3, 2)], [*TRIANGLE, (1.0, 1.0, 0.0)], binary=True)
    refused(tmp_path, "m.ply", "its PLY face 1 lists 4 values in 'vertex_indices', and its first 3")


def test_ascii_polygons_of_mixed_lengths_still_load(tmp_path):
    ply(tmp_path / "m.ply", [(0, 1, 2), (0, 1, 3, 2)], [*TRIANGLE, (1.0, 1.0, 0.0)])
    check_ply(tmp_path / "m.ply", "m.ply")
    (tmp_path / "s.yaml").write_text("objects: [{mesh: m.ply}]\n")
    assert len(resolve(load_scene(tmp_path / "s.yaml")).nodes[0].mesh.faces) == 3


def test_an_ascii_row_of_the_wrong_length_is_named_by_its_line(tmp_path):
    ply(tmp_path / "m.ply", [(0, 1, 2)], tail=b"")
    path = tmp_path / "m.ply"
    path.write_bytes(path.read_bytes().replace(b"\n1 0 0\n", b"\n1 0\n"))
    with pytest.raises(
        SceneError,
        match=r"line 11 \(its PLY vertex 1\) holds 2 values, and its header's vertex "
        r"properties call for 3",
    ):
        check_ply(path, "m.ply")


def test_mesh_budget_at_and_past_the_limit(tmp_path):
    """A header declaring the limit passes the budget (and is then truncated); one more is refused."""
    for index, limit in ((0, limits.MAX_MESH_VERTICES), (1, limits.MAX_MESH_FACES)):
        at = [3, 1]
        at[index] = limit
        path = ply(tmp_path / "m.ply", [(0, 1, 2)], binary=True, declared=tuple(at))
        with pytest.raises(SceneError, match="is truncated"):
            check_ply(path, "m.ply")
        at[index] = limit + 1
        path = ply(tmp_path / "m.ply", [(0, 1, 2)], binary=True, declared=tuple(at))
        with pytest.raises(
            SceneError, match=f"declares {limit + 1} (vertices|faces), over the limit of {limit}"
        ):
            check_ply(path, "m.ply")


def test_ply_header_at_and_past_the_limit(tmp_path):
    base = len(ply(tmp_path / "m.ply", [(0, 1, 2)]).read_bytes()) - len(b"0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n")
    at = ply(tmp_path / "m.ply", [(0, 1, 2)], header_pad=limits.MAX_PLY_HEADER_BYTES - base)
    assert at.read_bytes().index(b"end_header\n") + len(b"end_header\n") == limits.MAX_PLY_HEADER_BYTES
    check_ply(at, "m.ply")
    past = ply(tmp_path / "m.ply", [(0, 1, 2)], header_pad=limits.MAX_PLY_HEADER_BYTES - base + 1)
    with pytest.raises(SceneError, match=f"no end_header in its first {limits.MAX_PLY_HEADER_BYTES} bytes"):
        check_ply(past, "m.ply")


def test_an_off_is_held_to_its_counts(tmp_path):
    path = tmp_path / "m.off"
    rows = "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"
    path.write_text("OFF\n# a comment, and a blank line\n\n3 1 0\n" + rows)
    check_off(path, "m.off")
    path.write_text("OFF\n3 5 0\n" + rows)  # trimesh reads the one face it finds, silently
    with pytest.raises(
        SceneError,
        match=r"m\.off is truncated: it holds 4 rows, and its OFF header declares 3 vertices and 5 faces",
    ):
        check_off(path, "m.off")
    path.write_text(f"OFF\n3 {limits.MAX_MESH_FACES + 1} 0\n" + rows)
    with pytest.raises(SceneError, match=f"over the limit of {limits.MAX_MESH_FACES}"):
        check_off(path, "m.off")


def test_a_short_off_and_an_stl_past_the_budget_through_the_cli(tmp_path):
    """The checks as a render meets them (mesh_checks.check_mesh_file calls them by suffix)."""
    (tmp_path / "m.off").write_text("OFF\n3 5 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n")
    (tmp_path / "off.yaml").write_text("objects: [{mesh: m.off}]\n")
    run = batch(tmp_path, "off.yaml")
    assert_one_located_error(
        run, tmp_path, 2, "its OFF header declares 3 vertices and 5 faces", "off.yaml:1:18:"
    )
    # A binary STL's header claiming more triangles than the budget, its body as long as it claims
    # in a sparse file (nothing of it is read: the count decides first).
    stl = tmp_path / "m.stl"
    with open(stl, "wb") as f:
        f.write(b"\0" * 80 + struct.pack("<I", limits.MAX_MESH_FACES + 1))
        f.truncate(84 + 50 * (limits.MAX_MESH_FACES + 1))
    (tmp_path / "stl.yaml").write_text("objects: [{mesh: m.stl}]\n")
    run = batch(tmp_path, "stl.yaml")
    assert_one_located_error(run, tmp_path, 2, f"over the limit of {limits.MAX_MESH_FACES}", "stl.yaml:1:18:")


def one_face_materials(n: int, library: bool = True, groups: bool = True) -> str:
    """An OBJ of ``n`` one-face parts as exporters write them: g, usemtl, f (the MTL apart)."""
    text = ["mtllib m.mtl"] if library else []
    text += [f"v {k} 0 0\nv {k + 1} 0 0\nv {k} 1 0" for k in range(n)]
    for k in range(n):
        text += ([f"g g{k}"] if groups else []) + [f"usemtl m{k}", f"f {3 * k + 1} {3 * k + 2} {3 * k + 3}"]
    return "\n".join(text) + "\n"


def test_the_issues_obj_of_20000_one_face_materials_is_refused_from_its_text(tmp_path):
    # Before: 37.7 s and 459 MB with an MTL naming the materials; 126 s without one, 95 s of it
    # trimesh trying name_1, name_2, ... for each part. Now refused in 0.6 s, 67 MB.
    (tmp_path / "m.obj").write_text(one_face_materials(20_000, library=False))
    refused(tmp_path, "m.obj", f"has more than {limits.MAX_OBJ_PARTS} materials with faces (usemtl)")


def test_obj_parts_at_and_past_the_limit(tmp_path):
    """At the limit, without a library (every part named by the file: trimesh's slowest case), the
    file renders in the batch within the time bound (5.5 s here, the batch alone 0.7 s)."""
    (tmp_path / "m.obj").write_text(one_face_materials(limits.MAX_OBJ_PARTS, library=False))
    (tmp_path / "s.yaml").write_text("objects: [{mesh: m.obj}]\n")
    run = batch(tmp_path, "s.yaml")
    assert run.code == 0 and (tmp_path / "out" / "s.png").is_file(), run.err
    assert within_bound(run, tmp_path), run.seconds
    (tmp_path / "m.obj").write_text(one_face_materials(limits.MAX_OBJ_PARTS + 1, library=False))
    refused(tmp_path, "m.obj", f"has more than {limits.MAX_OBJ_PARTS} materials")


def test_groups_and_objects_cut_nothing(tmp_path):
    # g and o lines do not split an OBJ (trimesh's defaults): 20 000 one-face groups are one part.
    (tmp_path / "m.obj").write_text(one_face_materials(20_000, library=False).replace("usemtl m", "o o"))
    check_obj_cost(tmp_path / "m.obj", "m.obj")
    (tmp_path / "s.yaml").write_text("objects: [{mesh: m.obj}]\n")
    assert len(resolve(load_scene(tmp_path / "s.yaml")).nodes) == 1


def test_usemtl_lines_at_and_past_the_limit(tmp_path):
    def alternating(n: int) -> str:
        return "v 0 0 0\nv 1 0 0\nv 0 1 0\n" + "usemtl a\nf 1 2 3\nusemtl b\nf 1 2 3\n" * (n // 2)

    path = tmp_path / "m.obj"
    path.write_text(alternating(limits.MAX_OBJ_MATERIAL_SWITCHES))
    check_obj_cost(path, "m.obj")
    path.write_text(alternating(limits.MAX_OBJ_MATERIAL_SWITCHES) + "usemtl a\n")
    with pytest.raises(SceneError, match=f"more than {limits.MAX_OBJ_MATERIAL_SWITCHES} usemtl lines"):
        check_obj_cost(path, "m.obj")


def test_obj_vertices_and_triangles_at_and_past_the_limit(tmp_path):
    path = tmp_path / "m.obj"
    for word, limit in ((b"v 0 0 0\n", limits.MAX_MESH_VERTICES), (b"vt 0 0\n", limits.MAX_MESH_VERTICES)):
        path.write_bytes(word * limit + b"f 1 1 1\n")
        check_obj_cost(path, "m.obj")
        path.write_bytes(word * (limit + 1) + b"f 1 1 1\n")
        with pytest.raises(SceneError, match=f"more than {limit} vertices"):
            check_obj_cost(path, "m.obj")
    quads = limits.MAX_MESH_FACES // 2  # two triangles each
    path.write_bytes(b"v 0 0 0\n" + b"f 1 1 1 1\n" * quads)
    check_obj_cost(path, "m.obj")
    path.write_bytes(b"v 0 0 0\n" + b"f 1 1 1 1\n" * quads + b"f 1 1 1\n")
    with pytest.raises(SceneError, match=f"more than {limits.MAX_MESH_FACES} triangles"):
        check_obj_cost(path, "m.obj")


def test_text_values_at_and_past_the_limit(tmp_path):
    per_line = 2**18  # half a MiB a line, within the line limit
    lines = limits.MAX_MESH_TEXT_VALUES // per_line
    path = tmp_path / "m.obj"
    path.write_bytes((b"v" + b" 0" * per_line + b"\n") * lines)
    check_obj_cost(path, "m.obj")
    path.write_bytes((b"v" + b" 0" * per_line + b"\n") * lines + b"vn 0\n")
    with pytest.raises(SceneError, match=f"more than {limits.MAX_MESH_TEXT_VALUES} values"):
        check_obj_cost(path, "m.obj")


def test_line_length_at_and_past_the_limit(tmp_path):
    path = tmp_path / "m.obj"
    path.write_bytes(b"v 0 0 0\n#" + b"x" * (limits.MAX_MESH_LINE_BYTES - 1) + b"\nf 1 1 1\n")
    check_obj_cost(path, "m.obj")
    path.write_bytes(b"v 0 0 0\n#" + b"x" * limits.MAX_MESH_LINE_BYTES + b"\nf 1 1 1\n")
    with pytest.raises(
        SceneError, match=f"its line at byte 8 is over the limit of {limits.MAX_MESH_LINE_BYTES} bytes"
    ):
        check_obj_cost(path, "m.obj")


def _seconds(tmp_path, name: str, text: str) -> tuple[float, int]:
    """The faster of two resolves (reading the OBJ ``text``, building its parts) and its nodes."""
    (tmp_path / f"{name}.obj").write_text(text)
    (tmp_path / f"{name}.yaml").write_text(f"objects: [{{mesh: {name}.obj}}]\n")
    best, nodes = float("inf"), 0
    for _ in range(2):
        start = time.perf_counter()
        nodes = len(resolve(load_scene(tmp_path / f"{name}.yaml")).nodes)
        best = min(best, time.perf_counter() - start)
    return best, nodes


def test_the_cost_of_one_face_groups_grows_linearly(tmp_path):
    """Four times the groups take at most ten times as long (quadratic would be sixteen). Measured
    here: as parts (g, usemtl, f, with an MTL), 256 in 0.58 s and 1024 in 2.1 s (3.7x); as groups of
    one part (g, f), 5000 in 0.1 s and 20 000 in 0.5 s (4.4x). Before, 20 000 parts took 37.7 s
    (5000: 4 s), and 126 s without an MTL."""
    (tmp_path / "m.mtl").write_text("".join(f"newmtl m{k}\nKd 0.5 0.5 0.5\n" for k in range(1024)))
    _seconds(tmp_path, "warm", one_face_materials(16))  # trimesh's import, outside the timing
    parts = [_seconds(tmp_path, f"p{n}", one_face_materials(n)) for n in (256, 1024)]
    assert [nodes for _, nodes in parts] == [256, 1024]
    assert parts[1][0] < 10 * parts[0][0], parts
    groups = [
        _seconds(tmp_path, f"g{n}", one_face_materials(n, library=False).replace("usemtl m", "# m"))
        for n in (5000, 20_000)
    ]
    assert [nodes for _, nodes in groups] == [1, 1]
    assert groups[1][0] < 10 * groups[0][0], groups
