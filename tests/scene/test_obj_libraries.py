"""How an OBJ's mtllib lines and an MTL's map_Kd lines are read before trimesh opens them
(lighthouse/scene/mesh_checks.py): names with spaces, several libraries on one line, every map
option skipped with its own count of arguments, and bytes that are not UTF-8."""

from __future__ import annotations

import pytest

from lighthouse.scene import load_scene, resolve
from lighthouse.scene.mesh_checks import _obj_names
from tests.scene.test_mesh_file_errors import warned

FACE = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"


@pytest.mark.parametrize(
    "options",
    [
        "-bm 0.5",
        "-blendu on",
        "-blendv off",
        "-clamp on",
        "-mm 0 1",
        "-o 1 2 3",
        "-s 1 1 1",
        "-t 0 0 0",
        "-imfchan r",  # an option this table does not know: one argument, as most have
        "-o 1 2 3 -s 2 2 2 -bm 0.3 -mm 0.1 0.9",
    ],
)
def test_each_map_option_is_skipped_with_its_arguments(options):
    assert _obj_names(f"map_Kd {options} my tex.png", "map_Kd") == ["my tex.png"]


def test_a_one_word_name_after_options_is_the_name_alone():
    """Counted from the option, not from the end: a name of two words would hide the difference."""
    assert _obj_names("map_Kd -s 1 1 1 tex.png", "map_Kd") == ["tex.png"]
    assert _obj_names("map_Kd -mm 0 1 -o 1 1 1 tex.png", "map_Kd") == ["tex.png"]


def test_a_keyword_with_no_name_names_nothing():
    assert _obj_names("mtllib", "mtllib") == [] and _obj_names("map_Kd -s 1 1 1", "map_Kd") == []


def test_a_library_after_other_lines_is_checked(tmp_path):
    (tmp_path / "m.obj").write_text("# made by hand\no part\n" + "mtllib gone.mtl\n" + FACE)
    said, _ = warned(tmp_path, "m.obj")
    assert said.startswith(
        f"mesh file {tmp_path / 'm.obj'}: the material library 'gone.mtl' it names is missing;"
    )


def test_several_libraries_on_one_line_are_each_read(tmp_path):
    (tmp_path / "a.mtl").write_text("newmtl a\nKd 1 0 0\n")
    (tmp_path / "b.mtl").write_text("newmtl b\nKd 0 1 0\nmap_Kd -s 1 1 1 lost paint.png\n")
    (tmp_path / "m.obj").write_text("mtllib a.mtl b.mtl\n" + FACE)
    said, scene = warned(tmp_path, "m.obj")
    assert "m.obj: the texture 'lost paint.png' (map_Kd in b.mtl) is missing;" in said
    assert {tmp_path / "a.mtl", tmp_path / "b.mtl"} <= scene.files


def test_one_library_whose_name_has_spaces(tmp_path):
    (tmp_path / "my lib.mtl").write_text("newmtl a\nKd 1 0 0\nmap_Kd -o 0 0 0 gone.png\n")
    (tmp_path / "m.obj").write_text("mtllib my lib.mtl\n" + FACE)
    said, _ = warned(tmp_path, "m.obj")
    assert "the texture 'gone.png' (map_Kd in my lib.mtl) is missing;" in said


def test_bytes_that_are_not_utf8_are_read_past(tmp_path):
    (tmp_path / "m.mtl").write_bytes(b"# caf\xe9\nnewmtl a\nKd 1 0 0\n")
    (tmp_path / "m.obj").write_bytes(b"# \xff\xfe latin-1 \xe9\nmtllib m.mtl\n" + FACE.encode())
    (tmp_path / "s.yaml").write_text("objects: [{mesh: m.obj}]\n")
    assert len(resolve(load_scene(tmp_path / "s.yaml")).nodes) == 1
