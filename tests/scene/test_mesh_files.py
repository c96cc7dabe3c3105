"""Mesh files' own structure and materials: glTF node hierarchy and per-primitive materials, OBJ
.mtl, PLY vertex colours, the precedence of the scene over the file, and parts by name."""

from __future__ import annotations

import logging

import numpy as np
import pytest

from lighthouse.errors import SceneError
from lighthouse.scene import load_scene, resolve
from tests.handderived.hand import local, srgb_decode, t
from tests.mesh_builders import png_bytes, quad, write_gltf

MATERIALS = [
    {"name": "red", "pbrMetallicRoughness": {"baseColorFactor": [0.5, 0.25, 0.125, 1], "metallicFactor": 1}},
    {
        "name": "decal",
        "pbrMetallicRoughness": {"baseColorTexture": {"index": 0}},
        "emissiveFactor": [1, 0, 0],
        "normalTexture": {"index": 0},
    },
]
NODES = [
    {
        "name": "body",
        "mesh": 0,
        "translation": [1, 0, 0],
        "rotation": [0, 0.7071068, 0, 0.7071068],
        "children": [1],
    },
    {"name": "wheels", "mesh": 0, "translation": [0, 2, 0], "scale": [2, 2, 2]},
    {"name": "paint", "mesh": 1},
    {"name": "sticker", "mesh": 2},
]


def car(tmp_path, suffix=".glb", wrap=33071):
    meshes = [
        {**quad(), "material": 0},
        {**quad(), "colors": [[1, 0, 0], [0, 1, 0], [0, 0, 1], [1, 1, 1]]},
        {**quad(), "material": 1},
    ]
    return write_gltf(
        tmp_path / f"car{suffix}",
        meshes,
        NODES,
        MATERIALS,
        images=[png_bytes([200, 40, 30])],
        samplers=[{"wrapS": wrap, "wrapT": wrap}],
        textures=[{"source": 0, "sampler": 0}],
        bin_name="car.bin" if suffix == ".gltf" else None,
    )


def scene(tmp_path, objects: str, overrides=()):
    (tmp_path / "s.yaml").write_text(f"objects: {objects}\nrender: {{size: [64, 64]}}\n")
    return resolve(load_scene(tmp_path / "s.yaml", overrides))


@pytest.mark.parametrize("suffix", [".glb", ".gltf"])
def test_a_gltf_becomes_one_node_per_part_in_file_order_under_the_object(tmp_path, suffix):
    car(tmp_path, suffix)
    r = scene(tmp_path, f"[{{name: car, mesh: car{suffix}, translate: [0, 0, -3]}}]")
    assert [n.name for n in r.nodes] == ["car/body", "car/wheels", "car/paint", "car/sticker"]
    assert {n.index for n in r.nodes} == {0}  # the scene object's index, for explain and outlines
    body = t(0, 0, -3) @ local((1, 0, 0), (0, 90, 0), (1, 1, 1))
    np.testing.assert_allclose(r.nodes[0].matrix, body, atol=1e-6)
    # The child node composes under its parent: (T R) (T' S').
    np.testing.assert_allclose(r.nodes[1].matrix, body @ local((0, 2, 0), (0, 0, 0), (2, 2, 2)), atol=1e-6)


def test_each_part_has_its_files_material(tmp_path):
    car(tmp_path)
    body, wheels, paint, sticker = scene(tmp_path, "[{name: car, mesh: car.glb}]").nodes
    assert body.material.color == (0.5, 0.25, 0.125)  # the factor exactly (trimesh keeps 8 bits)
    assert body.albedo is None and body.material_from == "file"
    assert wheels.material.color == body.material.color  # one mesh, two nodes
    # Vertex colours arrive linear from glTF and are the colour: white underneath.
    assert paint.material.color == (1.0, 1.0, 1.0)
    np.testing.assert_allclose(paint.mesh.colors, [[1, 0, 0], [0, 1, 0], [0, 0, 1], [1, 1, 1]])
    # A texture without a factor: glTF's default factor 1; the sampler's clamp carried over.
    assert sticker.material.color == (1.0, 1.0, 1.0) and sticker.material.albedo_wrap == ("clamp", "clamp")
    assert sticker.albedo.shape == (4, 4, 4) and tuple(sticker.albedo[0, 0]) == (200, 40, 30, 255)
    assert body.unused == ("metallic-roughness",) and sticker.unused == ()  # its normal map is drawn
    assert [kind for kind, _, _ in sticker.maps] == ["normal"]
    assert not body.material.double_sided  # glTF's default: single-sided, culled as drawn
    assert sticker.material.emissive == (1.0, 0.0, 0.0)  # its emissiveFactor, drawn under every model


def test_repeat_is_a_samplers_default(tmp_path):
    car(tmp_path, wrap=10497)
    assert scene(tmp_path, "[{mesh: car.glb}]").nodes[3].material.albedo_wrap == ("repeat", "repeat")


def test_the_scene_wins_over_the_file_and_the_file_over_the_default(tmp_path):
    car(tmp_path)
    (tmp_path / "s.yaml").write_text(
        "objects:\n  - {name: car, mesh: car.glb, material: {color: [0, 1, 0]},\n"
        "     parts: {wheels: {material: {color: [0, 0, 1], shininess: 8}}}}\n"
        "  - {name: stl, mesh: tri.stl}\n"
    )
    (tmp_path / "tri.stl").write_text(
        "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\n"
        "endloop\nendfacet\nendsolid t\n"
    )
    r = resolve(load_scene(tmp_path / "s.yaml", ["objects.car.parts.sticker.material.ka=0.1"]))
    body, wheels, paint, sticker, stl = r.nodes
    assert body.material.color == (0, 1, 0) and body.material_from == "scene"
    assert wheels.material.color == (0, 0, 1) and wheels.material.shininess == 8
    assert body.material.shininess == 32  # the part's override stays the part's
    assert paint.material.color == (0, 1, 0)  # the scene's colour times the vertex colours
    # The scene's colour over the file's texture: each named for what it gave.
    assert sticker.material_from == "scene color, file texture" and sticker.albedo is not None
    assert stl.material.color == (0.8, 0.8, 0.8) and stl.material_from == "default"
    # A key written with its default value is still the scene's.
    r = resolve(load_scene(tmp_path / "s.yaml", ["objects[0].material.color=[0.8, 0.8, 0.8]"]))
    assert r.nodes[3].material.color == (0.8, 0.8, 0.8)


def test_set_reaches_a_part_by_name(tmp_path):
    car(tmp_path)
    r = scene(tmp_path, "[{name: car, mesh: car.glb}]", ["objects[0].parts.wheels.material.color=[1,0,0]"])
    assert [n.material.color for n in r.nodes[:2]] == [(0.5, 0.25, 0.125), (1, 0, 0)]


def test_an_unknown_part_is_a_located_error_listing_the_parts(tmp_path):
    car(tmp_path)
    with pytest.raises(SceneError) as exc:
        scene(tmp_path, "[{name: car, mesh: car.glb, parts: {wheel: {material: {color: [1, 0, 0]}}}}]")
    assert str(exc.value) == (
        f"{tmp_path / 's.yaml'}:1:46: objects[0].parts.wheel: car: 'car.glb' has no part named 'wheel' "
        "(its parts: body, wheels, paint, sticker)"
    )


def test_an_obj_reads_its_mtl_colour_and_texture_names_with_spaces(tmp_path):
    (tmp_path / "my tex.png").write_bytes(png_bytes([10, 200, 30]))
    (tmp_path / "my mat.mtl").write_text("newmtl green\nKd 0.5 0.25 1\nmap_Kd -s 1 1 1 my tex.png\n")
    (tmp_path / "m.obj").write_text(
        "mtllib my mat.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\nusemtl green\nf 1/1 2/2 3/3\n"
    )
    (node,) = scene(tmp_path, "[{mesh: m.obj}]").nodes
    # Kd is a display value, decoded from sRGB (to 8 bits, as trimesh keeps it).
    np.testing.assert_allclose(node.material.color, srgb_decode(np.array([128, 64, 255])), atol=1e-6)
    assert tuple(node.albedo[0, 0]) == (10, 200, 30, 255) and node.material_from == "file"


def test_ply_vertex_colours_are_decoded_from_srgb(tmp_path):
    (tmp_path / "c.ply").write_text(
        "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
        "property uchar red\nproperty uchar green\nproperty uchar blue\nelement face 1\n"
        "property list uchar int vertex_indices\nend_header\n"
        "0 0 0 255 0 0\n1 0 0 0 128 0\n0 1 0 0 0 64\n3 0 1 2\n"
    )
    (node,) = scene(tmp_path, "[{mesh: c.ply}]").nodes
    expected = srgb_decode(np.array([[255, 0, 0], [0, 128, 0], [0, 0, 64]]))
    np.testing.assert_allclose(node.mesh.colors, expected, atol=1e-6)
    assert node.material.color == (1.0, 1.0, 1.0) and node.material_from == "file"


def test_a_successful_load_logs_nothing(tmp_path, capsys, caplog):
    car(tmp_path)
    # An OBJ referring to a material it never defines makes trimesh log; a plain install's missing
    # optional packages do too. None of it may reach the user.
    (tmp_path / "x.mtl").write_text("newmtl a\nKd 1 0 0\n")
    (tmp_path / "x.obj").write_text("mtllib x.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl b\nf 1 2 3\n")
    with caplog.at_level(logging.DEBUG):
        scene(tmp_path, "[{mesh: car.glb}, {mesh: x.obj}]")
    assert [r for r in caplog.records if r.name.startswith("trimesh")] == []
    assert capsys.readouterr().err == ""
    assert not logging.getLogger("trimesh").disabled  # restored after loading


def test_what_a_file_brings_in_is_watched_and_an_edit_to_it_reloads(tmp_path):
    import os

    from lighthouse.scene.resolve import Resources

    write_gltf(tmp_path / "m.gltf", [quad(1.0)], [{"name": "q", "mesh": 0}], bin_name="m.bin")
    (tmp_path / "s.yaml").write_text("objects: [{mesh: m.gltf}]\n")
    file = load_scene(tmp_path / "s.yaml")
    res = Resources()
    resolved = resolve(file, res)
    assert {p.name for p in resolved.files} == {"m.gltf", "m.bin"}  # recorded by the mesh cache
    assert resolved.nodes[0].mesh.positions.max() == 0.5
    stamp = (tmp_path / "m.gltf").stat().st_mtime_ns
    # Only the buffer changes (a quad twice the size, same layout); the .gltf keeps its time.
    json_text = (tmp_path / "m.gltf").read_text()
    write_gltf(tmp_path / "m.gltf", [quad(2.0)], [{"name": "q", "mesh": 0}], bin_name="m.bin")
    (tmp_path / "m.gltf").write_text(json_text.replace('"max": [0.5, 0.5, 0.0]', '"max": [1.0, 1.0, 0.0]'))
    os.utime(tmp_path / "m.gltf", ns=(stamp, stamp))
    os.utime(tmp_path / "m.bin", ns=(stamp + 10**9, stamp + 10**9))
    assert resolve(file, res).nodes[0].mesh.positions.max() == 1.0


def test_nodes_carry_the_mesh_as_written_and_explain_reads_it_from_them(tmp_path):
    """A file's path and a primitive's name, detail and auto_tolerance as the scene wrote them, on
    every node (each part of a file too): explain and the reference read them there."""
    from dataclasses import replace

    from lighthouse.frame.explain import explain

    (tmp_path / "meshes").mkdir()
    car(tmp_path / "meshes")
    r = scene(
        tmp_path,
        "[{name: car, mesh: meshes/car.glb}, {name: ball, mesh: sphere, detail: auto, auto_tolerance: 2.5},"
        " {name: box, mesh: cube, detail: 3}]",
    )
    written = {n.name: (n.mesh_name, n.detail, n.auto_tolerance) for n in r.nodes}
    assert written == {
        **{f"car/{p}": ("meshes/car.glb", None, 1.0) for p in ("body", "wheels", "paint", "sticker")},
        "ball": ("sphere", "auto", 2.5),
        "box": ("cube", 3, 1.0),
    }
    lines = {ln.split(":")[0].strip(): ln for ln in explain(r) if ln.startswith("    ") and ": " in ln}
    assert (
        lines["car/body"].startswith("    car/body: meshes/car.glb, ")
        and "(detail default)" in lines["car/body"]
    )
    assert lines["ball"].startswith("    ball: sphere, ") and "<= 2.5" in lines["ball"]
    assert lines["box"].startswith("    box: cube, ") and lines["box"].endswith("(detail 3)")
    # From the node, not the scene file: a node's own mesh name is what explain says.
    moved = replace(r, nodes=(replace(r.nodes[-1], mesh_name="elsewhere.obj"), *r.nodes[:-1]))
    assert any(ln.startswith("    box: elsewhere.obj, ") for ln in explain(moved))
