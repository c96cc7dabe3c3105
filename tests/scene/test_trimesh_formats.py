"""OBJ, PLY, STL and OFF as trimesh reads them for lighthouse: the file's vertices as written
(process=False: no merging of coincident vertices, which would blend the colours either side of
a seam), an OBJ's materials as named parts, and a file trimesh cannot read as one sentence
naming its format."""

from __future__ import annotations

import numpy as np
import pytest

from lighthouse.errors import SceneError
from lighthouse.scene import resolve, scene_from_text


def nodes(tmp_path, name: str, text: str):
    (tmp_path / name).write_text(text)
    return resolve(scene_from_text(f"objects: [{{mesh: {name}}}]", str(tmp_path / "s.yaml"))).nodes


PLY_SEAM = """ply
format ascii 1.0
element vertex 6
property float x
property float y
property float z
property uchar red
property uchar green
property uchar blue
element face 2
property list uchar int vertex_indices
end_header
0 0 0 255 0 0
1 0 0 255 0 0
0 1 0 255 0 0
1 0 0 0 0 255
0 1 0 0 0 255
1 1 0 0 0 255
3 0 1 2
3 3 5 4
"""


def test_a_colour_seam_keeps_both_sides(tmp_path):
    """Two triangles meet along (1,0,0)-(0,1,0) with their own vertices, red on one side and blue
    on the other: six vertices, three of each colour (merged, the edge would be one colour)."""
    [node] = nodes(tmp_path, "seam.ply", PLY_SEAM)
    assert len(node.mesh.positions) == 6
    np.testing.assert_array_equal(node.mesh.colors, [[1, 0, 0]] * 3 + [[0, 0, 1]] * 3)


def test_an_objs_materials_are_its_named_parts(tmp_path):
    (tmp_path / "m.mtl").write_text("newmtl red\nKd 1 0 0\nnewmtl blue\nKd 0 0 1\n")
    obj = "mtllib m.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nv 2 0 0\nv 3 0 0\nv 2 1 0\nusemtl red\nf 1 2 3\nusemtl blue\nf 4 5 6\n"
    parts = {n.part: n for n in nodes(tmp_path, "m.obj", obj)}
    assert sorted(parts) == ["blue", "red"] and parts["red"].name == "objects[0]/red"
    assert parts["red"].material.color == (1.0, 0.0, 0.0) and parts["blue"].material.color == (0.0, 0.0, 1.0)
    assert parts["blue"].mesh.positions[:, 0].min() == 2.0  # each part its own triangle, in place
    np.testing.assert_array_equal(parts["blue"].matrix, np.eye(4))


@pytest.mark.parametrize(
    ("name", "text"),
    [
        ("a.off", "OFF\n3 1 0\n0 0 0\n1 0 0\nx y z\n3 0 1 2\n"),
        ("b.ply", PLY_SEAM.replace("0 1 0 255 0 0", "q 1 0 255 0 0")),
        (
            "c.stl",
            "solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 zz\nvertex 0 1 0\nendloop\nendfacet\nendsolid\n",
        ),
        ("d.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 x\n"),
    ],
)
def test_a_file_trimesh_cannot_read_names_its_format(tmp_path, name, text):
    with pytest.raises(SceneError) as exc:
        nodes(tmp_path, name, text)
    fmt = name.split(".")[1].upper()
    assert str(exc.value) == (
        f"{tmp_path / 's.yaml'}:1:18: objects[0].mesh: mesh file {tmp_path / name} is not a readable "
        f"{fmt} file (truncated or corrupt)"
    )


def test_face_colours_give_every_corner_its_faces_colour(tmp_path):
    """A PLY's colour per face: each face's three corners become vertices of their own, in that
    colour (sRGB 8-bit made linear: 128 is 0.2159), the faces renumbered over them."""
    header = PLY_SEAM.split("element face")[0].replace(
        "property uchar red\nproperty uchar green\nproperty uchar blue\n", ""
    )
    text = (
        header.replace("element vertex 6", "element vertex 4")
        + "element face 2\nproperty list uchar int vertex_indices\nproperty uchar red\nproperty uchar green\n"
        "property uchar blue\nend_header\n0 0 0\n1 0 0\n0 1 0\n1 1 0\n3 0 1 2 255 128 0\n3 1 3 2 0 0 255\n"
    )
    [node] = nodes(tmp_path, "faces.ply", text)
    assert len(node.mesh.positions) == 6 and node.mesh.faces.tolist() == [[0, 1, 2], [3, 4, 5]]
    np.testing.assert_allclose(node.mesh.colors, [[1, 0.2158605, 0]] * 3 + [[0, 0, 1]] * 3, atol=1e-7)
    np.testing.assert_array_equal(node.mesh.positions[3:], [[1, 0, 0], [1, 1, 0], [0, 1, 0]])
