"""The glTF reader's edges that the mutation run found unguarded (lighthouse/scene/gltf_read.py):
sparse substitutions at a view's offset, at the accessor's last element and repeated; integer
colours read normalized by their semantics whatever the accessor's flag; a texture without a
source; a map on the base colour texture's coordinates where its set and transform are the same,
else on the second pair;
a missing image file drawn without; a corrupt one named in its warning. Each by hand."""

from __future__ import annotations

import numpy as np
import pytest

from lighthouse.errors import SceneError
from lighthouse.scene import gltf_read
from lighthouse.scene.samplers import Sampler
from tests.mesh_builders import png_bytes, quad, write_gltf
from tests.scene.test_gltf_read import FLOAT, TRI, UBYTE, USHORT, nodes_of, raw_gltf


def sparse_doc(indices: list[int], offset: int = 0, value_offset: int = 0):
    """POSITION of 3 zeros (no view) with len(indices) substitutions read at the offsets given."""
    blob = (
        b"\0" * offset
        + np.uint16(indices).tobytes()
        + b"\0" * value_offset
        + np.float32([[2, 0, 0], [0, 2, 0]][: len(indices)]).tobytes()
    )
    sparse = {
        "count": len(indices),
        "indices": {"bufferView": 0, "byteOffset": offset, "componentType": USHORT},
        "values": {"bufferView": 1, "byteOffset": value_offset},
    }
    start = offset + 2 * len(indices)
    doc = {
        "nodes": [{"mesh": 0}],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}],
        "bufferViews": [
            {"buffer": 0, "byteLength": start},
            {"buffer": 0, "byteOffset": start, "byteLength": len(blob) - start},
        ],
        "accessors": [{"componentType": FLOAT, "count": 3, "type": "VEC3", "sparse": sparse,
                       "min": [0, 0, 0], "max": [2, 2, 0]}],
    }  # fmt: skip
    return blob, doc


def test_sparse_indices_and_values_are_read_at_their_offsets(tmp_path):
    blob, doc = sparse_doc([1, 2], offset=4, value_offset=8)
    [node] = nodes_of(tmp_path, raw_gltf(tmp_path, blob, doc))
    np.testing.assert_array_equal(node.mesh.positions, [[0, 0, 0], [2, 0, 0], [0, 2, 0]])


def test_the_last_element_may_be_substituted_and_one_past_it_may_not(tmp_path):
    blob, doc = sparse_doc([0, 2])
    [node] = nodes_of(tmp_path, raw_gltf(tmp_path, blob, doc))
    np.testing.assert_array_equal(node.mesh.positions, [[2, 0, 0], [0, 0, 0], [0, 2, 0]])
    blob, doc = sparse_doc([1, 3])
    with pytest.raises(SceneError, match=r"accessors\[0\]\.sparse\.indices: substitutes element 3 of 3$"):
        nodes_of(tmp_path, raw_gltf(tmp_path, blob, doc))


def test_a_repeated_sparse_index_is_refused(tmp_path):
    blob, doc = sparse_doc([1, 1])
    with pytest.raises(SceneError, match=r"accessors\[0\]\.sparse\.indices: are not strictly increasing"):
        nodes_of(tmp_path, raw_gltf(tmp_path, blob, doc))


def test_integer_colours_are_normalized_by_their_semantics_whatever_the_accessors_flag(tmp_path):
    """COLOR_0 of unsigned bytes without ``normalized: true`` (the spec requires the flag; files
    leave it out): read as 128/255, not 128."""
    colour = np.uint8([[128, 64, 32, 255]] * 3)
    blob = TRI.tobytes() + colour.tobytes()
    doc = {
        "nodes": [{"mesh": 0}],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "COLOR_0": 1}}]}],
        "bufferViews": [{"buffer": 0, "byteLength": 36}, {"buffer": 0, "byteOffset": 36, "byteLength": 12}],
        "accessors": [
            {"bufferView": 0, "componentType": FLOAT, "count": 3, "type": "VEC3",
             "min": [0, 0, 0], "max": [1, 1, 0]},
            {"bufferView": 1, "componentType": UBYTE, "count": 3, "type": "VEC4"},
        ],
    }  # fmt: skip
    [node] = nodes_of(tmp_path, raw_gltf(tmp_path, blob, doc))
    np.testing.assert_allclose(node.mesh.colors, [[128 / 255, 64 / 255, 32 / 255]] * 3, rtol=1e-7)


def test_a_texture_without_a_source_is_no_texture(tmp_path):
    """A texture whose image comes from an extension alone (KHR_texture_basisu has no ``source``):
    the part is drawn with its factor, not refused."""
    doc = {"textures": [{}], "samplers": []}
    info = {"index": 0}
    assert gltf_read._texture(doc, info) is None
    doc = {"textures": [{"source": 3}]}
    assert gltf_read._texture(doc, info) == (3, Sampler())  # repeat, trilinear: the defaults


@pytest.mark.parametrize(
    ("sampler", "wrap"),
    [
        ({"wrapT": 33071}, ("repeat", "clamp")),
        ({"wrapS": 33071}, ("clamp", "repeat")),
        ({}, ("repeat", "repeat")),
        ({"wrapS": 10497, "wrapT": 33648}, ("repeat", "mirror")),
    ],
)
def test_each_axis_has_its_wrap(sampler, wrap):
    doc = {"textures": [{"source": 0, "sampler": 0}], "samplers": [sampler]}
    assert gltf_read._texture(doc, {"index": 0}) == (0, Sampler(wrap))


OFFSET = {"KHR_texture_transform": {"offset": [0.25, 0]}}


@pytest.mark.parametrize(
    ("base", "occlusion", "second"),
    [
        (OFFSET, OFFSET, False),  # the same transform: the base colour texture's coordinates
        (OFFSET, None, True),  # the base colour texture's moved, the map's not: a second pair
        (None, OFFSET, True),
        (OFFSET, {"KHR_texture_transform": {"offset": [0.25, 0], "texCoord": 0}}, False),  # set 0 both
        (OFFSET, {"KHR_texture_transform": {"offset": [0.5, 0]}}, True),
        (None, {"KHR_texture_transform": {"texCoord": 1}}, True),  # the extension's set overrides
    ],
)
def test_a_map_reads_the_base_colour_textures_coordinates_or_a_second_pair(base, occlusion, second):
    doc = {
        "textures": [{"source": 0}],
        "materials": [
            {
                "pbrMetallicRoughness": {"baseColorTexture": {"index": 0, **({"extensions": base} if base else {})}},
                "occlusionTexture": {"index": 0, **({"extensions": occlusion} if occlusion else {})},
            }
        ],
    }
    m = gltf_read.material(doc, 0)
    assert [k for k, _, _ in m.maps] == ["occlusion"]
    assert m.second_maps == (("occlusion",) if second else ())
    if second:
        t = (occlusion or {}).get("KHR_texture_transform")
        want_set = (t or {}).get("texCoord", 0)
        want_transform = None if t is None else {k: v for k, v in t.items() if k != "texCoord"}
        assert m.second_uv == (want_set, want_transform)
    else:
        assert m.second_uv is None


def test_the_texture_coordinate_set_is_the_extensions_where_it_names_one():
    info = {"texCoord": 2, "extensions": {"KHR_texture_transform": {"texCoord": 1}}}
    assert gltf_read._texcoord_of(info) == 1
    assert gltf_read._texcoord_of({"texCoord": 2}) == 2
    assert gltf_read._texcoord_of({"extensions": {"KHR_texture_transform": {"offset": [0, 0]}}}) == 0
    assert gltf_read._transform_of({"extensions": {"KHR_texture_transform": {"offset": [1, 0], "texCoord": 1}}}) == {
        "offset": [1, 0]
    }


def textured(tmp_path, images):
    material = {"pbrMetallicRoughness": {"baseColorTexture": {"index": 0}}}
    write_gltf(tmp_path / "m.gltf", [{**quad(), "material": 0}], [{"mesh": 0}], [material],
               images=images, textures=[{"source": 0}])  # fmt: skip


def test_a_corrupt_image_is_named_in_its_warning_and_drawn_without(tmp_path):
    from lighthouse.scene import load_scene, resolve

    textured(tmp_path, [b"\x89PNG\r\n\x1a\n not a png at all"])
    (tmp_path / "s.yaml").write_text("objects: [{mesh: m.gltf}]\n")
    scene = resolve(load_scene(tmp_path / "s.yaml"))
    [node] = scene.nodes
    assert node.albedo is None
    said = [w for w in scene.warnings if "is not a readable image" in w]
    assert len(said) == 1 and "its texture 'images[0]'" in said[0] and "drawn without it" in said[0]


def test_an_embedded_image_reads_whole(tmp_path):
    """A data: URI's image: the bytes after its one comma (base64 has none)."""
    import base64

    png = png_bytes([[[10, 20, 30]] * 4] * 4)
    doc = {"images": [{"uri": "data:image/png;base64," + base64.b64encode(png).decode()}]}
    f = gltf_read.GltfFile(doc, None, {}, "m.gltf")
    assert f.image_bytes(0) == png
    assert f.image(0, "x")[0, 0].tolist() == [10, 20, 30, 255]
    assert not f.image(0, "x").flags.writeable


def test_a_missing_image_file_is_none(tmp_path):
    doc = {"images": [{"uri": "gone.png"}]}
    f = gltf_read.GltfFile(doc, None, {}, "m.gltf")  # mesh_checks found it missing: not beside
    assert f.image_bytes(0) is None and f.image(0, "x") is None


def tri_doc(**extra):
    """One triangle's POSITION (view 0) with the given extra document parts."""
    doc = {
        "bufferViews": [{"buffer": 0, "byteLength": 36}],
        "accessors": [{"bufferView": 0, "componentType": FLOAT, "count": 3, "type": "VEC3",
                       "min": [0, 0, 0], "max": [1, 1, 0]}],
    }  # fmt: skip
    doc.update(extra)
    return doc


def test_a_buffer_shorter_than_its_byte_length_is_refused_at_it(tmp_path):
    doc = tri_doc(nodes=[{"mesh": 0}], meshes=[{"primitives": [{"attributes": {"POSITION": 0}}]}])
    name = raw_gltf(tmp_path, TRI.tobytes(), doc)
    text = (tmp_path / name).read_text().replace('"byteLength": 36}]', '"byteLength": 40}]', 1)
    text = text.replace('"buffers": [{"byteLength": 36', '"buffers": [{"byteLength": 40')
    (tmp_path / name).write_text(text)
    with pytest.raises(SceneError, match=r"mesh file r\.gltf: buffers\[0\]: holds 36 of its 40 bytes"):
        gltf_read.GltfFile(__import__("json").loads(text), None, {}, "r.gltf").buffer(0)


def test_without_scenes_every_root_is_drawn_once_through_its_children(tmp_path):
    """3.5: no scene, so the roots (nodes no node names as a child) are drawn, each child through
    its parent: nodes 0 (with child 1) and 2; node 1 is not drawn a second time on its own."""
    doc = {"nodes": [{"children": [1]}, {}, {}]}
    assert gltf_read.scene_nodes(doc) == [0, 1, 2]


def two_meshes(tmp_path, indices_of_second, mode=None):
    """Mesh 0 a good triangle; mesh 1's primitive 0 the one under test, its indices as given."""
    idx = np.uint16(indices_of_second)
    blob = TRI.tobytes() + idx.tobytes() + b"\0" * (-len(idx.tobytes()) % 4)
    second = {"attributes": {"POSITION": 0}, "indices": 1, **({"mode": mode} if mode is not None else {})}
    doc = tri_doc(
        nodes=[{"mesh": 0, "name": "good", "children": [1]}, {"mesh": 1, "name": "odd"}],
        meshes=[{"primitives": [{"attributes": {"POSITION": 0}}]}, {"primitives": [second]}],
    )
    doc["bufferViews"].append({"buffer": 0, "byteOffset": 36, "byteLength": len(idx.tobytes())})
    doc["accessors"].append({"bufferView": 1, "componentType": USHORT, "count": len(idx), "type": "SCALAR"})
    return raw_gltf(tmp_path, blob, doc)


def beside(tmp_path, name: str) -> str:
    """The file with its buffer moved from a data URI to r.bin beside it: its indices are then read
    by the reader alone (the checks of the JSON see only what is embedded)."""
    import base64
    import json

    doc = json.loads((tmp_path / name).read_text())
    uri = doc["buffers"][0]["uri"]
    (tmp_path / "r.bin").write_bytes(base64.b64decode(uri.split(",", 1)[1]))
    doc["buffers"][0]["uri"] = "r.bin"
    (tmp_path / name).write_text(json.dumps(doc))
    return name


def test_an_index_one_past_the_vertices_is_refused_at_its_primitive(tmp_path):
    name = beside(tmp_path, two_meshes(tmp_path, [0, 1, 3]))
    with pytest.raises(SceneError) as exc:
        nodes_of(tmp_path, name)
    text = str(exc.value)
    assert "meshes[1].primitives[0].indices: accessors[1] holds the vertex index 3, past the 3 vertices" in text
    [_, odd] = nodes_of(tmp_path, two_meshes(tmp_path, [0, 1, 2]))  # the last vertex is fine
    assert odd.mesh.triangles == 1


def test_a_strip_of_two_indices_draws_nothing_and_the_rest_is_drawn(tmp_path):
    [node] = nodes_of(tmp_path, two_meshes(tmp_path, [0, 1], mode=5))
    assert node.part == "good" and node.mesh.triangles == 1


def test_points_before_triangles_in_one_mesh_leave_the_triangles_drawn(tmp_path):
    """A mesh's first primitive draws nothing (points), its second is a triangle: both read."""
    doc = tri_doc(
        nodes=[{"mesh": 0, "name": "m"}],
        meshes=[{"primitives": [{"attributes": {"POSITION": 0}, "mode": 0}, {"attributes": {"POSITION": 0}},
                                {"attributes": {"POSITION": 0}}]}],
    )  # fmt: skip
    parts = nodes_of(tmp_path, raw_gltf(tmp_path, TRI.tobytes(), doc))
    assert [p.part for p in parts] == ["m_1", "m_2"]  # the k-th primitive, k > 0, is named <name>_k
