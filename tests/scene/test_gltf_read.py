"""A glTF read by its specification (lighthouse/scene/gltf_read.py), each case worked by hand:
COLOR_0 multiplied into a material's colour (glTF 2.0, 3.7.2.1) and the spec's default material
without one, unnamed materials' exact factors, normalized integer accessors, byteStride, sparse
substitutions, strips and fans with their winding, the texture coordinate set a texture names, the
scene's nodes only, and flat normals where the file gives none. Mid-grey values throughout: 0 and 1
survive an 8-bit or sRGB round trip that 0.5 does not."""

from __future__ import annotations

import base64
import json
import math
from pathlib import Path

import numpy as np
import pytest

from lighthouse.errors import SceneError
from lighthouse.scene import load_scene, resolve
from tests.mesh_builders import quad, write_gltf

FLOAT, UBYTE, USHORT, UINT = 5126, 5121, 5123, 5125
MID = [0.5, 0.25, 0.125]  # exact in binary; 8 bits would make them 0.502, 0.251, 0.125


def nodes_of(tmp_path: Path, name: str, extra: str = ""):
    (tmp_path / "s.yaml").write_text(f"objects:\n  - {{mesh: {name}{extra}}}\n")
    return resolve(load_scene(tmp_path / "s.yaml")).nodes


def test_vertex_colours_multiply_a_material_and_stand_alone_without_one(tmp_path):
    coloured = {**quad(), "colors": [MID] * 4}
    materials = [{"pbrMetallicRoughness": {"baseColorFactor": [0.5, 0.5, 0.5, 1]}}]  # unnamed
    write_gltf(
        tmp_path / "m.gltf", [{**coloured, "material": 0}, coloured], [{"mesh": 0}, {"mesh": 1}], materials
    )
    with_material, without = nodes_of(tmp_path, "m.gltf")
    # The factor exactly as written (not trimesh's 8-bit 0.502), COLOR_0 kept beside it.
    assert with_material.material.color == (0.5, 0.5, 0.5)
    assert np.array_equal(with_material.mesh.colors, np.float32([MID] * 4))
    # No material: the spec's default, base colour factor 1, so the vertex colours are the colour.
    assert without.material.color == (1.0, 1.0, 1.0) and np.array_equal(
        without.mesh.colors, np.float32([MID] * 4)
    )


def test_the_scene_colour_still_wins_over_the_file(tmp_path):
    write_gltf(tmp_path / "m.gltf", [quad()], [{"mesh": 0}])
    [node] = nodes_of(tmp_path, "m.gltf", ", material: {color: [0.25, 0.5, 0.75]}")
    assert node.material.color == (0.25, 0.5, 0.75)


def raw_gltf(tmp_path: Path, blob: bytes, doc: dict) -> str:
    doc = {"asset": {"version": "2.0"}, "scenes": [{"nodes": [0]}], "scene": 0, **doc}
    doc["buffers"] = [{"byteLength": len(blob), "uri": "data:;base64," + base64.b64encode(blob).decode()}]
    (tmp_path / "r.gltf").write_text(json.dumps(doc))
    return "r.gltf"


TRI = np.float32([[0, 0, 0], [1, 0, 0], [0, 1, 0]])


def test_an_interleaved_view_with_normalized_colours_and_texcoords(tmp_path):
    """One view, byteStride 20: position (12 bytes), COLOR_0 as normalized unsigned bytes (4), and
    TEXCOORD_0 as normalized unsigned shorts (4): each read at its own offset."""
    colour = np.uint8([[128, 64, 32, 255]] * 3)
    uv = np.uint16([[0, 0], [65535, 0], [0, 32768]])
    rows = b"".join(TRI[i].tobytes() + colour[i].tobytes() + uv[i].tobytes() for i in range(3))
    doc = {
        "nodes": [{"mesh": 0}],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "COLOR_0": 1, "TEXCOORD_0": 2}}]}],
        "bufferViews": [{"buffer": 0, "byteLength": len(rows), "byteStride": 20}],
        "accessors": [
            {"bufferView": 0, "componentType": FLOAT, "count": 3, "type": "VEC3",
             "min": [0, 0, 0], "max": [1, 1, 0]},
            {"bufferView": 0, "byteOffset": 12, "componentType": UBYTE, "normalized": True, "count": 3,
             "type": "VEC4"},
            {"bufferView": 0, "byteOffset": 16, "componentType": USHORT, "normalized": True, "count": 3,
             "type": "VEC2"},
        ],
    }  # fmt: skip
    [node] = nodes_of(tmp_path, raw_gltf(tmp_path, rows, doc))
    np.testing.assert_allclose(node.mesh.positions, TRI)
    np.testing.assert_allclose(
        node.mesh.colors, [[128 / 255, 64 / 255, 32 / 255]] * 3, rtol=1e-7
    )  # linear, no sRGB
    # glTF's v runs down; lighthouse's up: v' = 1 - v. 32768 / 65535 = 0.500008.
    np.testing.assert_allclose(node.mesh.uvs, [[0, 1], [1, 1], [0, 1 - 32768 / 65535]], rtol=1e-6)


def test_a_sparse_accessor_substitutes_its_elements(tmp_path):
    """POSITION with no view (zeros, 3.6.2.3) and two substitutions: vertices 1 and 2."""
    blob = np.uint16([1, 2]).tobytes() + np.float32([[2, 0, 0], [0, 2, 0]]).tobytes()
    sparse = {
        "count": 2,
        "indices": {"bufferView": 0, "componentType": USHORT},
        "values": {"bufferView": 1},
    }
    doc = {
        "nodes": [{"mesh": 0}],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}],
        "bufferViews": [{"buffer": 0, "byteLength": 4}, {"buffer": 0, "byteOffset": 4, "byteLength": 24}],
        "accessors": [{"componentType": FLOAT, "count": 3, "type": "VEC3", "sparse": sparse,
                       "min": [0, 0, 0], "max": [2, 2, 0]}],
    }  # fmt: skip
    [node] = nodes_of(tmp_path, raw_gltf(tmp_path, blob, doc))
    np.testing.assert_array_equal(node.mesh.positions, [[0, 0, 0], [2, 0, 0], [0, 2, 0]])
    # Indices out of order are the file's error, at the field.
    blob = np.uint16([2, 1]).tobytes() + blob[4:]
    with pytest.raises(SceneError, match=r"accessors\[0\]\.sparse\.indices: are not strictly increasing"):
        nodes_of(tmp_path, raw_gltf(tmp_path, blob, doc))
    doc["accessors"][0]["sparse"]["count"] = 4
    with pytest.raises(SceneError, match=r"accessors\[0\]\.sparse\.count: 4 substitutions, more than"):
        nodes_of(tmp_path, raw_gltf(tmp_path, blob, doc))


@pytest.mark.parametrize(
    ("mode", "faces"),
    [
        (5, [[0, 1, 2], [2, 1, 3]]),  # strip: triangle 1 is p1, p3, p2 ... as p2, p1, p3 keeps CCW
        (6, [[1, 2, 0], [2, 3, 0]]),  # fan: p_{i+1}, p_{i+2}, p_0
    ],
)
def test_strips_and_fans_keep_their_winding(tmp_path, mode, faces):
    square = np.float32([[0, 0, 0], [1, 0, 0], [0, 1, 0], [1, 1, 0]] if mode == 5 else
                        [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]])  # fmt: skip
    doc = {
        "nodes": [{"mesh": 0}],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "mode": mode}]}],
        "bufferViews": [{"buffer": 0, "byteLength": 48}],
        "accessors": [{"bufferView": 0, "componentType": FLOAT, "count": 4, "type": "VEC3",
                       "min": [0, 0, 0], "max": [1, 1, 0]}],
    }  # fmt: skip
    [node] = nodes_of(tmp_path, raw_gltf(tmp_path, square.tobytes(), doc))
    f = np.asarray(node.mesh.faces)
    p = np.asarray(node.mesh.positions)
    # Every triangle faces +z (counter-clockwise seen from +z), as the file's order means.
    normals = np.cross(p[f[:, 1]] - p[f[:, 0]], p[f[:, 2]] - p[f[:, 0]])
    assert (normals[:, 2] > 0).all() and len(f) == 2
    assert sorted(map(sorted, f.tolist())) == sorted(map(sorted, faces))


def test_the_texture_coordinate_set_the_texture_names(tmp_path):
    from tests.mesh_builders import png_bytes

    m = {**quad(), "material": 0}
    path = write_gltf(
        tmp_path / "m.gltf", [m], [{"mesh": 0}],
        [{"pbrMetallicRoughness": {"baseColorTexture": {"index": 0, "texCoord": 1}}}],
        images=[png_bytes([64, 128, 192])], textures=[{"source": 0}],
    )  # fmt: skip
    doc = json.loads(path.read_text())
    prim = doc["meshes"][0]["primitives"][0]
    # TEXCOORD_1: the same coordinates halved (an accessor of its own over new bytes)
    blob = base64.b64decode(doc["buffers"][0]["uri"].split(",", 1)[1])
    uv1 = np.float32([[0, 0.5], [0.5, 0.5], [0.5, 0], [0, 0]])  # glTF's v down
    doc["bufferViews"].append({"buffer": 0, "byteOffset": len(blob), "byteLength": uv1.nbytes})
    blob += uv1.tobytes()
    doc["accessors"].append(
        {"bufferView": len(doc["bufferViews"]) - 1, "componentType": FLOAT, "count": 4, "type": "VEC2"}
    )
    prim["attributes"]["TEXCOORD_1"] = len(doc["accessors"]) - 1
    doc["buffers"] = [{"byteLength": len(blob), "uri": "data:;base64," + base64.b64encode(blob).decode()}]
    path.write_text(json.dumps(doc))
    [node] = nodes_of(tmp_path, "m.gltf")
    np.testing.assert_allclose(node.mesh.uvs, [[0, 0.5], [0.5, 0.5], [0.5, 1], [0, 1]])
    assert node.albedo is not None and tuple(node.albedo[0, 0, :3]) == (64, 128, 192)


def test_only_the_scene_nodes_are_drawn_and_parts_are_named_by_node_then_mesh(tmp_path):
    meshes = [{**quad(), "name": "Plate"}, {**quad(z=1), "name": "Lid"}]
    nodes = [{"name": "front", "mesh": 0}, {"mesh": 1}, {"mesh": 0, "name": "front"}, {"mesh": 1}]
    path = write_gltf(tmp_path / "m.gltf", meshes, nodes)
    doc = json.loads(path.read_text())
    doc["scenes"] = [{"nodes": [0, 1, 2]}, {"nodes": [3]}]  # node 3 is in the other scene
    path.write_text(json.dumps(doc))
    nodes = nodes_of(tmp_path, "m.gltf")
    assert [n.part for n in nodes] == ["front", "Lid", "front_2"]


def test_a_primitive_without_normals_is_flat_by_the_spec(tmp_path):
    """Two triangles folded along a shared edge: flat normals are each face's, where creasing at
    the default 30 degrees would smooth a 20-degree fold."""
    fold = np.float32([[0, 0, 0], [1, 0, 0], [0, 1, 0], [-1, 0, -0.3639702]])  # tan 20 deg = 0.364
    doc = {
        "nodes": [{"mesh": 0}],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1}]}],
        "bufferViews": [{"buffer": 0, "byteLength": 48}, {"buffer": 0, "byteOffset": 48, "byteLength": 24}],
        "accessors": [
            {"bufferView": 0, "componentType": FLOAT, "count": 4, "type": "VEC3",
             "min": [-1, 0, -0.3639702], "max": [1, 1, 0]},
            {"bufferView": 1, "componentType": UINT, "count": 6, "type": "SCALAR"},
        ],
    }  # fmt: skip
    blob = fold.tobytes() + np.uint32([0, 1, 2, 0, 2, 3]).tobytes()
    [node] = nodes_of(tmp_path, raw_gltf(tmp_path, blob, doc))
    n = np.asarray(node.mesh.normals)
    p, f = np.asarray(node.mesh.positions), np.asarray(node.mesh.faces)
    for tri in f:
        face = np.cross(p[tri[1]] - p[tri[0]], p[tri[2]] - p[tri[0]])
        face /= np.linalg.norm(face)
        np.testing.assert_allclose(n[tri], [face] * 3, atol=1e-6)


def test_the_colours_render_as_exact_linear_values(session, tmp_path):
    """Lambert under a directional light along the view, straight onto a quad: every pixel is its
    albedo, factor x COLOR_0 = 0.5 x (0.5, 0.25, 0.125), and with no material COLOR_0 itself.
    measured: exactly equal for both (0.0); asserted within 1e-6, float32 rounding of the products."""
    coloured = {**quad(2.0), "colors": [MID] * 4}
    materials = [{"pbrMetallicRoughness": {"baseColorFactor": [0.5, 0.5, 0.5, 1]}}]
    write_gltf(tmp_path / "m.gltf", [{**coloured, "material": 0}, coloured], [{"mesh": 0}], materials)
    write_gltf(tmp_path / "n.gltf", [coloured], [{"mesh": 0}])
    for name, albedo in (("m.gltf", [0.25, 0.125, 0.0625]), ("n.gltf", MID)):
        (tmp_path / "s.yaml").write_text(
            "camera: {projection: orthographic, position: [0, 0, 5], target: [0, 0, 0], height: 1}\n"
            "lights: [{type: directional, direction: [0, 0, -1]}]\n"
            f"objects: [{{mesh: {name}}}]\nshading: {{model: lambert}}\nrender: {{size: [16, 16]}}\n"
        )
        image = session.render(resolve(load_scene(tmp_path / "s.yaml")))
        np.testing.assert_allclose(image[..., :3].reshape(-1, 3), [albedo] * 256, atol=1e-6)


def test_a_required_extension_refuses_the_file(tmp_path):
    path = write_gltf(tmp_path / "m.gltf", [quad()], [{"mesh": 0}])
    doc = json.loads(path.read_text())
    doc["extensionsUsed"] = doc["extensionsRequired"] = ["KHR_draco_mesh_compression"]
    path.write_text(json.dumps(doc))
    with pytest.raises(SceneError) as exc:
        nodes_of(tmp_path, "m.gltf")
    assert str(exc.value).endswith(
        "m.gltf: extensionsRequired[0]: KHR_draco_mesh_compression: the file requires an extension "
        "lighthouse does not read (glTF 2.0 says not to draw it without)"
    )
    del doc["extensionsRequired"]  # only used: drawn
    path.write_text(json.dumps(doc))
    assert len(nodes_of(tmp_path, "m.gltf")) == 1


def test_a_samplers_filters_and_wraps_are_drawn_not_listed(tmp_path):
    from tests.mesh_builders import png_bytes

    def unused(sampler: dict) -> tuple:
        write_gltf(
            tmp_path / "m.gltf", [{**quad(), "material": 0}], [{"mesh": 0}],
            [{"pbrMetallicRoughness": {"baseColorTexture": {"index": 0}}, "doubleSided": True}],
            images=[png_bytes([64, 128, 192])], samplers=[sampler], textures=[{"source": 0, "sampler": 0}],
        )  # fmt: skip
        return nodes_of(tmp_path, "m.gltf")[0].unused

    # each drawn (tests/render/test_mirrored_wrap.py, tests/render/test_texture_filters.py)
    assert unused({}) == ()
    assert unused({"magFilter": 9728}) == ()
    assert unused({"minFilter": 9986, "wrapS": 33648}) == ()


def test_points_and_lines_are_listed_as_not_drawn_and_single_sided_is_drawn_culled(tmp_path):
    """The spec draws points and lines, which lighthouse does not: --explain says so, once, on the
    file's first part (the corpus's MeshPrimitiveModes has 4). A single-sided material (doubleSided:
    false, the default) is drawn as the spec says, culled (tests/render/test_single_sided.py), so
    it is not listed."""
    from pathlib import Path

    corpus = Path(__file__).parents[1] / "corpus" / "files"
    (tmp_path / "s.yaml").write_text(f"objects: [{{mesh: {corpus / 'MeshPrimitiveModes.gltf'}}}]\n")
    from lighthouse.scene.resolve import Resources

    nodes = resolve(load_scene(tmp_path / "s.yaml"), Resources(allow=(corpus,))).nodes
    assert len(nodes) == 3 and "points and lines (4 primitives)" in nodes[0].unused
    assert not any("points" in u for n in nodes[1:] for u in n.unused)
    write_gltf(tmp_path / "m.gltf", [{**quad(), "material": 0}], [{"mesh": 0}], [{}])  # open, single-sided
    write_gltf(tmp_path / "n.gltf", [quad()], [{"mesh": 0}])  # the default material: single-sided too
    write_gltf(tmp_path / "d.gltf", [{**quad(), "material": 0}], [{"mesh": 0}], [{"doubleSided": True}])
    for name, double in (("m.gltf", False), ("n.gltf", False), ("d.gltf", True)):
        [node] = nodes_of(tmp_path, name)
        assert node.unused == () and node.material.double_sided is double, name


def test_the_texture_transform_moves_the_coordinates(tmp_path):
    """KHR_texture_transform, worked by hand at the quad's corner whose glTF coordinates are (1, 0)
    (lighthouse's (1, 1): v runs down in glTF): scale (0.5, 0.5) gives (0.5, 0); a quarter turn,
    [[cos, sin], [-sin, cos]] = [[0, 1], [-1, 0]], gives (0, -0.5); the offset (0.5, 0) gives
    (0.5, -0.5), which is lighthouse's (0.5, 1.5). The transform is drawn, so not listed."""
    from tests.mesh_builders import png_bytes

    transform = {"offset": [0.5, 0.0], "rotation": math.pi / 2, "scale": [0.5, 0.5]}
    write_gltf(
        tmp_path / "m.gltf", [{**quad(), "material": 0}], [{"mesh": 0}],
        [{"pbrMetallicRoughness": {"baseColorTexture": {"index": 0, "extensions": {"KHR_texture_transform": transform}}},
          "doubleSided": True}],
        images=[png_bytes([64, 128, 192])], textures=[{"source": 0}],
    )  # fmt: skip
    [node] = nodes_of(tmp_path, "m.gltf")
    corner = np.flatnonzero(np.all(np.isclose(quad()["uvs"], [1, 1]), axis=1))[0]
    np.testing.assert_allclose(node.mesh.uvs[corner], [0.5, 1.5], atol=1e-6)
    assert node.unused == ()
    bad = {"offset": [0.5], "rotation": 0}
    write_gltf(
        tmp_path / "m.gltf", [{**quad(), "material": 0}], [{"mesh": 0}],
        [{"pbrMetallicRoughness": {"baseColorTexture": {"index": 0, "extensions": {"KHR_texture_transform": bad}}}}],
        images=[png_bytes([64, 128, 192])], textures=[{"source": 0}],
    )  # fmt: skip
    with pytest.raises(SceneError, match=r"KHR_texture_transform\.offset: expected 2 numbers"):
        nodes_of(tmp_path, "m.gltf")
