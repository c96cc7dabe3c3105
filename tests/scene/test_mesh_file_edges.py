"""Mesh-file edges the mutation run found unguarded: which world matrices mirror; a glTF's own
normals kept as written and its broken ones mended at the object's crease angle; what the first
part lists as not drawn kept when points are added to it; an OBJ whose material library is
missing drawn in the object's material (not trimesh's stand-in), and one over the size limit
refused by name; a PLY's own texture repeating. Each worked by hand."""

from __future__ import annotations

import numpy as np
import pytest

from lighthouse import limits, maths
from lighthouse.errors import SceneError
from lighthouse.scene import load_scene, resolve, scene_from_text
from tests.mesh_builders import png_bytes, quad, write_gltf
from tests.scene.test_obj_materials_read import PLY_TEXTURED


@pytest.mark.parametrize(
    ("diagonal", "mirrored"),
    [((1, 1, 1), False), ((0.5, 0.5, 0.5), False), ((2, 3, 4), False), ((-1, 1, 1), True), ((-1, -1, -1), True),
     ((-1, -1, 1), False)],
)  # fmt: skip
def test_a_matrix_mirrors_where_its_determinant_is_negative(diagonal, mirrored):
    m = np.diag([*diagonal, 1.0])
    assert maths.mirrors(m) is mirrored


def nodes(tmp_path, yaml: str = "objects: [{mesh: m.gltf}]\n"):
    (tmp_path / "s.yaml").write_text(yaml)
    return resolve(load_scene(tmp_path / "s.yaml"))


def test_a_gltfs_own_normals_are_kept_as_written(tmp_path):
    """Normals leaning off the quad's face (a smooth surface's, as exports write them) are the
    file's: not the faces' average that stands in where a file has none."""
    lean = [[0.6, 0.0, 0.8], [0.0, 0.6, 0.8], [-0.6, 0.0, 0.8], [0.0, -0.6, 0.8]]
    write_gltf(tmp_path / "m.gltf", [{**quad(), "normals": lean}], [{"mesh": 0}])
    [node] = nodes(tmp_path).nodes
    np.testing.assert_allclose(node.mesh.normals, lean, atol=1e-7)


def test_a_broken_normal_is_mended_at_the_objects_crease_angle(tmp_path):
    """Two triangles folded 13.9 degrees along their shared edge, that edge's normals zero in the
    file: mended by the creased normal at the object's crease angle (30 degrees), which averages
    both faces there (about 7 degrees from each), not by one face's flat normal (0 from one)."""
    t = np.tan(np.radians(10))
    p = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [1, 1, t]])
    mesh = {
        "positions": p.tolist(),
        "normals": [[0, 0, 1], [0, 0, 0], [0, 0, 0], [-t, -t, 1]],
        "indices": [0, 1, 2, 2, 1, 3],
    }
    write_gltf(tmp_path / "m.gltf", [mesh], [{"mesh": 0}])
    [node] = nodes(tmp_path).nodes
    shared = np.isclose(node.mesh.positions, [1, 0, 0], atol=1e-7).all(axis=1)
    n = node.mesh.normals[shared].astype(np.float64)
    faces = np.array([[0, 0, 1.0], np.cross(p[1] - p[2], p[3] - p[2])])
    faces /= np.linalg.norm(faces, axis=1, keepdims=True)
    angles = np.degrees(np.arccos(np.clip(n @ faces.T, -1, 1)))
    assert len(n) == 1 and (angles > 5.0).all() and (angles < 9.0).all(), angles  # measured: 7.07, 6.88


def test_the_first_parts_own_unused_list_is_kept_when_points_are_added(tmp_path):
    material = {"pbrMetallicRoughness": {"baseColorTexture": {"index": 0}, "metallicFactor": 0.5}}
    points = {**quad(), "name": "dots"}
    write_gltf(
        tmp_path / "m.gltf", [{**quad(), "material": 0}, points], [{"mesh": 0}, {"mesh": 1}], [material],
        images=[png_bytes([[[9, 9, 9]] * 4] * 4)], samplers=[{"magFilter": 9728}],
        textures=[{"source": 0, "sampler": 0}],
    )  # fmt: skip
    import json

    doc = json.loads((tmp_path / "m.gltf").read_text())
    doc["meshes"][1]["primitives"][0]["mode"] = 0  # points
    (tmp_path / "m.gltf").write_text(json.dumps(doc))
    [node] = nodes(tmp_path).nodes
    assert node.unused == ("metallic-roughness", "points and lines (1 primitive)")


TRIANGLE = "v 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl red\nf 1 2 3\n"


def test_an_obj_whose_library_is_missing_wears_the_objects_material(tmp_path):
    (tmp_path / "m.obj").write_text("mtllib gone.mtl\n" + TRIANGLE)
    scene = nodes(tmp_path, "objects: [{mesh: m.obj, material: {color: [0.25, 0.5, 0.75]}}]\n")
    [node] = scene.nodes
    assert node.material.color == (0.25, 0.5, 0.75) and node.albedo is None
    assert any("the material library 'gone.mtl' it names is missing" in w for w in scene.warnings)


def test_an_obj_library_over_the_size_limit_is_refused_by_name(tmp_path, monkeypatch):
    (tmp_path / "m.obj").write_text("mtllib big.mtl\n" + TRIANGLE)
    (tmp_path / "big.mtl").write_text("newmtl red\nKd 1 0 0\n" + "# padding\n" * 100)
    monkeypatch.setattr(limits, "MAX_MESH_FILE_BYTES", 400)  # the .obj is 67 bytes, the .mtl 1020
    with pytest.raises(SceneError) as exc:
        nodes(tmp_path, "objects: [{mesh: m.obj}]\n")
    text = str(exc.value)
    assert "big.mtl: cannot read the material library of mesh file " in text, text
    assert "m.obj: 1020 bytes, over the limit of 400" in text and "\n" not in text, text


def test_a_plys_own_texture_repeats(tmp_path):
    (tmp_path / "t.png").write_bytes(png_bytes([[[200, 40, 30]] * 4] * 4))
    (tmp_path / "m.ply").write_text(PLY_TEXTURED.format(texture="t.png"))
    [node] = resolve(scene_from_text("objects: [{mesh: m.ply}]", str(tmp_path / "s.yaml"))).nodes
    assert node.albedo is not None and node.material.albedo_wrap == ("repeat", "repeat")


def test_a_material_of_the_missing_library_wears_the_objects_material(tmp_path):
    """One library there, one missing: a part whose material the present one does not define
    (it was the missing one's) wears the object's material, not trimesh's grey stand-in."""
    (tmp_path / "a.mtl").write_text("newmtl blue\nKd 0 0 1\n")
    (tmp_path / "m.obj").write_text("mtllib a.mtl\nmtllib gone.mtl\n" + TRIANGLE)
    [node] = nodes(tmp_path, "objects: [{mesh: m.obj, material: {color: [0.25, 0.5, 0.75]}}]\n").nodes
    assert node.material.color == (0.25, 0.5, 0.75) and node.albedo is None


def test_an_mtl_texture_cut_short_is_one_located_line_naming_it(tmp_path):
    """Its header is whole (the budget passes), its pixels are missing: found decoding."""
    from tests.scene.test_obj_materials_read import png_header

    (tmp_path / "m.mtl").write_text("newmtl red\nKd 1 1 1\nmap_Kd t.png\n")
    png_header(tmp_path / "t.png", 4, 4)
    (tmp_path / "m.obj").write_text("mtllib m.mtl\nvt 0 0\nvt 1 0\nvt 0 1\n" + TRIANGLE.replace("f 1 2 3", "f 1/1 2/2 3/3"))
    with pytest.raises(SceneError) as exc:
        nodes(tmp_path, "objects: [{mesh: m.obj}]\n")
    text = str(exc.value)
    assert "the texture 't.png' (material 'red') is not a readable image" in text and "\n" not in text, text


def gltf_with_bin(tmp_path, extra_buffer=None):
    """A triangle whose buffer is r.bin beside it, and an extra buffer entry (first) if given."""
    import json

    from tests.scene.test_gltf_read import FLOAT, TRI

    (tmp_path / "r.bin").write_bytes(TRI.tobytes())
    buffers = ([extra_buffer] if extra_buffer else []) + [{"byteLength": 36, "uri": "r.bin"}]
    k = len(buffers) - 1
    doc = {
        "asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}], "nodes": [{"mesh": 0}],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}],
        "buffers": buffers, "bufferViews": [{"buffer": k, "byteLength": 36}],
        "accessors": [{"bufferView": 0, "componentType": FLOAT, "count": 3, "type": "VEC3",
                       "min": [0, 0, 0], "max": [1, 1, 0]}],
    }  # fmt: skip
    (tmp_path / "m.gltf").write_text(json.dumps(doc))


def test_a_buffer_over_the_size_limit_is_refused_by_name(tmp_path, monkeypatch):
    import os

    gltf_with_bin(tmp_path)

    monkeypatch.setattr(limits, "MAX_MESH_FILE_BYTES", os.path.getsize(tmp_path / "m.gltf") + 1)
    (tmp_path / "r.bin").write_bytes(b"\0" * (os.path.getsize(tmp_path / "m.gltf") + 10))
    with pytest.raises(SceneError) as exc:
        nodes(tmp_path)
    text = str(exc.value)
    assert "r.bin: cannot read the buffer of mesh file " in text and "over the limit of" in text, text


def test_a_missing_buffer_after_an_embedded_one_is_still_found_missing(tmp_path):
    """The check goes on past an embedded buffer to the ones beside the file."""
    gltf_with_bin(tmp_path, extra_buffer={"byteLength": 4, "uri": "data:;base64,AAAAAA=="})
    (tmp_path / "r.bin").unlink()
    with pytest.raises(SceneError, match=r"the buffer 'r\.bin' it names is missing"):
        nodes(tmp_path)
