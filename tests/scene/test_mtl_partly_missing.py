"""An OBJ whose libraries are partly there: the materials the present library defines are drawn
as it says, the others (trimesh's grey stand-ins for what it never read) as the object's; and a
texture an MTL names outside the scene's folders is refused, naming it as the file's texture."""

from __future__ import annotations

import pytest

from lighthouse.errors import SceneError
from lighthouse.scene import resolve, scene_from_text

TWO_TRIANGLES = (
    "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 2 0 0\nv 3 0 0\nv 2 1 0\nusemtl red\nf 1 2 3\nusemtl other\nf 4 5 6\n"
)


def test_a_present_librarys_materials_are_drawn_beside_a_missing_ones(tmp_path):
    (tmp_path / "m.mtl").write_text("newmtl red\nKd 1 0 0\n")
    (tmp_path / "m.obj").write_text("mtllib m.mtl\nmtllib gone.mtl\n" + TWO_TRIANGLES)
    scene = resolve(scene_from_text("objects: [{mesh: m.obj}]", str(tmp_path / "s.yaml")))
    [warning] = scene.warnings
    assert "the material library 'gone.mtl' it names is missing" in warning
    by_x = sorted(scene.nodes, key=lambda n: n.mesh.positions[:, 0].min())
    assert by_x[0].material.color == (1.0, 0.0, 0.0) and by_x[0].material_from == "file"  # red, defined
    assert by_x[1].material.color == (0.8, 0.8, 0.8) and by_x[1].material_from == "default"  # other


def test_a_texture_outside_the_scenes_folders_is_refused(tmp_path):
    (tmp_path / "in").mkdir()
    (tmp_path / "secret.png").write_bytes(b"\x89PNG")
    (tmp_path / "in" / "m.mtl").write_text("newmtl red\nKd 1 0 0\nmap_Kd ../secret.png\n")
    (tmp_path / "in" / "m.obj").write_text("mtllib m.mtl\n" + TWO_TRIANGLES)
    with pytest.raises(SceneError) as exc:
        resolve(scene_from_text("objects: [{mesh: m.obj}]", str(tmp_path / "in" / "s.yaml")))
    assert str(exc.value) == (
        f"{tmp_path / 'in' / 's.yaml'}:1:18: objects[0].mesh: mesh file {tmp_path / 'in' / 'm.obj'}: its "
        "texture '../secret.png' is outside the folders this scene may read (its own folder and the "
        "working directory); --allow-read DIR allows another"
    )


@pytest.mark.parametrize(
    ("line", "outside"),
    [
        ("mtllib ../secret lib.mtl", "../secret lib.mtl"),
        ("mtllib ../secret.mtl here.mtl", "../secret.mtl here.mtl"),  # the whole line, tried first
        ("mtllib gone.mtl ../secret.mtl", "../secret.mtl"),  # the line is no file: each name is tried
    ],
)
def test_a_library_outside_the_scenes_folders_is_refused_by_name(tmp_path, line, outside):
    """A name with a space, and two names: the whole rest of the line is the name tried first,
    then (where no such file is there) each name, all under the policy; the one outside is refused
    in words naming it as the file's material library."""
    (tmp_path / "in").mkdir()
    (tmp_path / "secret lib.mtl").write_text("newmtl red\nKd 1 0 0\n")
    (tmp_path / "secret.mtl").write_text("newmtl red\nKd 1 0 0\n")
    (tmp_path / "in" / "here.mtl").write_text("newmtl red\nKd 1 0 0\n")
    (tmp_path / "in" / "m.obj").write_text(line + "\n" + TWO_TRIANGLES)
    with pytest.raises(SceneError) as exc:
        resolve(scene_from_text("objects: [{mesh: m.obj}]", str(tmp_path / "in" / "s.yaml")))
    assert str(exc.value).endswith(
        f"mesh file {tmp_path / 'in' / 'm.obj'}: its material library '{outside}' is outside the folders "
        "this scene may read (its own folder and the working directory); --allow-read DIR allows another"
    ), str(exc.value)
