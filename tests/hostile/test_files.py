"""Hostile files made here (too big, special or odd to keep in git): a FIFO, /dev/zero, a huge
list, a symlink loop, paths with a NUL or of 5000 characters, decompression bombs, float32-breaking
mesh files, and output that cannot be written."""

from __future__ import annotations

import os
import struct
import zlib

from lighthouse import limits
from tests.hostile.harness import assert_one_located_error, batch, within_bound


def png_header(path, width: int, height: int) -> None:
    """A PNG that claims ``width`` x ``height`` in a few bytes (its pixel data never comes)."""

    def chunk(kind: bytes, data: bytes) -> bytes:
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data))

    ihdr = struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0)
    path.write_bytes(
        b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", ihdr) + chunk(b"IDAT", zlib.compress(b"")) + chunk(b"IEND", b"")
    )


def test_a_fifo_is_refused_before_it_is_opened(tmp_path):
    os.mkfifo(tmp_path / "scene.yaml")
    run = batch(tmp_path, "scene.yaml")
    assert_one_located_error(run, tmp_path, 2, "it is a FIFO, not a regular file", "scene.yaml: ")


def test_dev_zero_is_refused_before_it_is_read(tmp_path):
    run = batch(tmp_path, "/dev/zero")
    assert_one_located_error(run, tmp_path, 2, "it is a device, not a regular file", "/dev/zero: ")


def test_a_directory_as_the_scene(tmp_path):
    (tmp_path / "d.yaml").mkdir()
    run = batch(tmp_path, "d.yaml")  # click's own check of the argument refuses it first
    assert run.code == 2 and "'d.yaml' is a directory" in run.err[-1] and not run.errors()


def test_a_file_past_the_size_limit_is_refused_unread(tmp_path):
    # Ten million list items (20 MB): before the limit it took 9.5 GB; now refused by its size.
    (tmp_path / "big.yaml").write_text("objects: [{mesh: sphere}]\nx: [" + "0," * 10_000_000 + "0]\n")
    run = batch(tmp_path, "big.yaml")
    assert_one_located_error(run, tmp_path, 2, f"over the limit of {limits.MAX_SCENE_BYTES}", "big.yaml: ")


def test_a_list_past_the_value_limit_stops_while_composing(tmp_path):
    # Under the size limit (4 MB), past the value limit: stopped at the value that passes it,
    # within the time and memory bounds.
    (tmp_path / "list.yaml").write_text("objects: [{mesh: sphere}]\nx: [" + "0," * 2_000_000 + "0]\n")
    run = batch(tmp_path, "list.yaml")
    assert_one_located_error(run, tmp_path, 2, f"more than {limits.MAX_YAML_NODES} values", "list.yaml:2:")


def test_a_symlink_loop_as_a_mesh(tmp_path):
    os.symlink("loop_b.obj", tmp_path / "loop_a.obj")
    os.symlink("loop_a.obj", tmp_path / "loop_b.obj")
    (tmp_path / "s.yaml").write_text("objects: [{mesh: loop_a.obj}]\n")
    run = batch(tmp_path, "s.yaml")
    assert_one_located_error(run, tmp_path, 2, "mesh file not found", "s.yaml:1:18: objects[0].mesh: ")


def test_a_mesh_path_of_5000_characters(tmp_path):
    (tmp_path / "s.yaml").write_text("objects: [{mesh: " + "a" * 5000 + ".obj}]\n")
    run = batch(tmp_path, "s.yaml")
    assert_one_located_error(run, tmp_path, 2, "over the limit of 4096", "s.yaml:1:18: objects[0].mesh: ")


def test_mesh_coordinates_beyond_float32(tmp_path):
    (tmp_path / "far.obj").write_text("v 0 0 0\nv 1e39 0 0\nv 0 1 0\nf 1 2 3\n")
    (tmp_path / "s.yaml").write_text("objects: [{mesh: far.obj}]\n")
    run = batch(tmp_path, "s.yaml")
    assert_one_located_error(run, tmp_path, 2, "far.obj has vertex coordinates beyond float32", "s.yaml:1:")


def test_a_decompression_bomb_texture_is_refused_from_its_header(tmp_path):
    png_header(tmp_path / "bomb.png", 16384, 16384)
    (tmp_path / "s.yaml").write_text("objects: [{mesh: plane, material: {albedo_map: bomb.png}}]\n")
    run = batch(tmp_path, "s.yaml")
    assert_one_located_error(run, tmp_path, 2, "over the limit of", "s.yaml:1:")


def test_an_albedo_map_past_the_pixel_budget_is_not_decoded(tmp_path):
    png_header(tmp_path / "big.png", 10_000, 10_000)  # decoded, this took 1.8 GB
    (tmp_path / "s.yaml").write_text("objects: [{mesh: plane, material: {albedo_map: big.png}}]\n")
    run = batch(tmp_path, "s.yaml")
    line = assert_one_located_error(run, tmp_path, 2, "10000x10000 is 100000000 pixels", "s.yaml:1:")
    assert "objects[0].material.albedo_map" in line


def test_output_under_a_file_fails_that_scene_only(tmp_path):
    (tmp_path / "out").mkdir()
    (tmp_path / "hostile.yaml").write_text("render: {size: [16, 16]}\nobjects: [{mesh: sphere}]\n")
    (tmp_path / "out" / "hostile.png").mkdir()  # the target is a directory
    run = batch(tmp_path, "hostile.yaml")
    # Refused before rendering (lighthouse.output.targets) or when written: one line, never internal.
    assert run.code in (1, 2) and len(run.errors()) == 1 and "hostile.png" in run.errors()[0], run.err
    assert run.errors()[0].startswith("error: ")


def test_bench_refuses_zero_frames(tmp_path):
    from tests.hostile.harness import lighthouse

    (tmp_path / "s.yaml").write_text("objects: [{mesh: sphere}]\n")
    run = lighthouse("bench", "s.yaml", "--frames", "0", cwd=tmp_path)
    assert run.code == 2 and "0 is not in the range x>=1" in "\n".join(run.err)


def test_check_spaces_of_a_singular_world_matrix(tmp_path):
    from tests.hostile.harness import CORPUS, lighthouse

    scene = tmp_path / "s.yaml"
    scene.write_text((CORPUS / "singular_world_matrix.yaml").read_text())
    run = lighthouse("check", "--spaces", "s.yaml", cwd=tmp_path)
    assert run.code == 2 and len(run.errors()) == 1, run.err
    assert (
        run.errors()[0].startswith("error: s.yaml:4:38: objects[1].scale: ")
        and "beyond float32" in run.err[0]
    )


def test_output_under_a_file_is_one_error(tmp_path):
    from tests.hostile.harness import GOOD, lighthouse

    (tmp_path / "afile").write_text("")
    (tmp_path / "s.yaml").write_text(GOOD)
    run = lighthouse("render", "s.yaml", "-o", "afile/x.png", cwd=tmp_path)
    assert run.code == 1 and run.errors() == [
        "error: s.yaml: cannot write the image: a file is where a folder must be (afile)"
    ], run.err
    run = lighthouse(
        "compare", "s.yaml", "--vary", "shading.model=phong,lambert", "-o", "afile/x.png", cwd=tmp_path
    )
    assert run.code == 1 and run.errors() == [
        "error: cannot write the sheet afile/x.png: a file is where a folder must be (afile)"
    ], run.err


def test_a_chain_of_2000_parents_renders_within_the_bound(tmp_path):
    """Before: 16.7 s (the cycle check and the shading check scanned every mark per object); 2.8 s now."""
    lines = ["render: {size: [16, 16]}", "objects:", "  - {mesh: sphere, name: o0}"]
    lines += [f"  - {{name: o{i}, parent: o{i - 1}}}" for i in range(1, 2000)]
    (tmp_path / "chain.yaml").write_text("\n".join(lines) + "\n")
    run = batch(tmp_path, "chain.yaml")
    assert run.code == 0 and not run.errors() and within_bound(run, tmp_path), (run.err, run.seconds)
    assert (tmp_path / "out" / "chain.png").is_file()
