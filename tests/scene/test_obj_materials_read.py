"""An OBJ's material as trimesh reads it, at the edges the other tests leave: a bare mtllib line
(no name) is no library, a texture's UVs past [0, 1] tile (an MTL map repeats), and a texture
over the pixel budget is refused naming the file it is."""

from __future__ import annotations

import pytest

from lighthouse.errors import SceneError
from lighthouse.scene import resolve, scene_from_text
from tests.hostile.test_files import png_header
from tests.mesh_builders import png_bytes

TRIANGLE = "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 2 0\nvt 0 2\nusemtl a\nf 1/1 2/2 3/3\n"


def load(tmp_path, obj: str):
    (tmp_path / "m.obj").write_text(obj)
    return resolve(scene_from_text("objects: [{mesh: m.obj}]", str(tmp_path / "s.yaml")))


def test_a_bare_mtllib_line_names_no_library(tmp_path):
    scene = load(tmp_path, "mtllib\n" + TRIANGLE)
    assert scene.warnings == () and len(scene.nodes) == 1


def test_an_mtl_texture_repeats(tmp_path):
    (tmp_path / "m.mtl").write_text("newmtl a\nKd 1 1 1\nmap_Kd t.png\n")
    (tmp_path / "t.png").write_bytes(png_bytes([10, 20, 30]))
    [node] = load(tmp_path, "mtllib m.mtl\n" + TRIANGLE).nodes
    assert node.albedo is not None and node.material.albedo_wrap == ("repeat", "repeat")


def test_an_mtl_texture_over_the_budget_is_refused_by_name(tmp_path):
    (tmp_path / "m.mtl").write_text("newmtl a\nKd 1 1 1\nmap_Kd big.png\n")
    png_header(tmp_path / "big.png", 9000, 9000)
    with pytest.raises(SceneError) as exc:
        load(tmp_path, "mtllib m.mtl\n" + TRIANGLE)
    text = str(exc.value)
    assert "big.png" in text and "over the limit of 67108864" in text and "\n" not in text, text


PLY_TEXTURED = """ply
format ascii 1.0
comment TextureFile {texture}
element vertex 3
property float x
property float y
property float z
property float s
property float t
element face 1
property list uchar int vertex_indices
end_header
0 0 0 0 0
1 0 0 1 0
0 1 0 0 1
3 0 1 2
"""


@pytest.mark.parametrize(
    ("side", "said"), [(9000, "is too large: 9000x9000 is 81000000 pixels"), (4, "is not a readable image")]
)
def test_a_ply_texture_trimesh_finds_is_held_to_the_budget(tmp_path, side, said):
    """A PLY names its texture in a comment, which trimesh reads and opens lazily: its size is
    checked from the header before it is decoded, and a texture cut short is one located line."""
    png_header(tmp_path / "t.png", side, side)  # a header, no pixel data
    (tmp_path / "m.ply").write_text(PLY_TEXTURED.format(texture="t.png"))
    with pytest.raises(SceneError) as exc:
        resolve(scene_from_text("objects: [{mesh: m.ply}]", str(tmp_path / "s.yaml")))
    text = str(exc.value)
    assert said in text and "the texture of material" in text and "\n" not in text, text
