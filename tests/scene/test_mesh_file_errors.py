"""Every mesh-file failure is one located line saying what is wrong with the file, in words; none
of the loader's own text (``Expecting ',' delimiter``, ``setting an array element``, a bare
``TestScene.bin``) reaches the user. Broken files are made here from good ones."""

from __future__ import annotations

import pytest

from lighthouse.errors import SceneError
from lighthouse.scene import load_scene, resolve
from tests.mesh_builders import box_triangles, png_bytes, quad, write_gltf, write_stl


def error_of(tmp_path, mesh: str, extra: str = "") -> str:
    (tmp_path / "s.yaml").write_text(f"objects:\n  - {{mesh: '{mesh}'{extra}}}\n")
    with pytest.raises(SceneError) as exc:
        resolve(load_scene(tmp_path / "s.yaml"))
    text = str(exc.value)
    prefix = f"{tmp_path / 's.yaml'}:2:"
    assert text.startswith(prefix) and "\n" not in text
    return text.split(": ", 1)[1]  # the key path and message, after the location


def warned(tmp_path, mesh: str, extra: str = "", res=None):
    """(its one warning, after the location and key path; its resolved scene) for a file that draws."""
    (tmp_path / "s.yaml").write_text(f"objects:\n  - {{mesh: '{mesh}'{extra}}}\n")
    scene = resolve(load_scene(tmp_path / "s.yaml"), res)
    [warning] = scene.warnings
    prefix = f"{tmp_path / 's.yaml'}:2:12: objects[0].mesh: "
    assert warning.startswith(prefix) and scene.advice == (warning,)  # --strict fails on it
    return warning[len(prefix) :], scene


def glb(tmp_path, name="m.glb", **kw):
    return write_gltf(tmp_path / name, [{**quad(), **kw.pop("mesh", {})}], [{"name": "q", "mesh": 0}], **kw)


def test_a_truncated_glb(tmp_path):
    data = glb(tmp_path).read_bytes()
    (tmp_path / "m.glb").write_bytes(data[:300])
    assert error_of(tmp_path, "m.glb") == (
        f"objects[0].mesh: mesh file {tmp_path / 'm.glb'} is truncated: 300 of its {len(data)} bytes"
    )


def test_a_glb_that_is_not_one(tmp_path):
    (tmp_path / "m.glb").write_bytes(b"PK\x03\x04 not a glb at all, a zip")
    assert error_of(tmp_path, "m.glb").endswith("is not a GLB file (no binary glTF header)")


def test_a_gltf_whose_json_ends_early_or_is_malformed(tmp_path):
    text = write_gltf(tmp_path / "m.gltf", [quad()], [{"mesh": 0}]).read_text()
    (tmp_path / "m.gltf").write_text(text[: len(text) // 2])
    assert error_of(tmp_path, "m.gltf").endswith("m.gltf is truncated: its glTF JSON ends early")
    (tmp_path / "m.gltf").write_text(text.replace('"asset"', '"asset" "x"', 1))
    assert error_of(tmp_path, "m.gltf").endswith("is corrupt: malformed glTF JSON at line 1, column 10")


def test_a_gltf_without_its_bin_names_the_buffer(tmp_path):
    write_gltf(tmp_path / "m.gltf", [quad()], [{"mesh": 0}], bin_name="TestScene.bin")
    (tmp_path / "TestScene.bin").unlink()
    assert error_of(tmp_path, "m.gltf") == (
        f"objects[0].mesh: mesh file {tmp_path / 'm.gltf'}: the buffer 'TestScene.bin' it names is missing"
    )


def test_a_gltf_with_a_short_bin(tmp_path):
    write_gltf(tmp_path / "m.gltf", [quad()], [{"mesh": 0}], bin_name="b.bin")
    data = (tmp_path / "b.bin").read_bytes()
    (tmp_path / "b.bin").write_bytes(data[:10])
    assert error_of(tmp_path, "m.gltf").endswith(
        f"its buffer 'b.bin' is truncated: 10 of its {len(data)} bytes"
    )


def test_a_texture_a_gltf_names_that_is_missing_is_drawn_without(tmp_path):
    """Every viewer draws the file with its base colour factor: so does lighthouse, with a warning."""
    path = write_gltf(
        tmp_path / "m.gltf",
        [{**quad(), "material": 0}],
        [{"mesh": 0}],
        [
            {
                "name": "paint",
                "pbrMetallicRoughness": {
                    "baseColorTexture": {"index": 0},
                    "baseColorFactor": [0.5, 0.25, 0.125, 1],
                },
            }
        ],
        textures=[{"source": 0}],
    )
    text = path.read_text().replace('"textures"', '"images": [{"uri": "paint%20job.png"}], "textures"')
    path.write_text(text)
    said, scene = warned(tmp_path, "m.gltf")
    assert said == (
        f"mesh file {tmp_path / 'm.gltf'}: the texture 'paint job.png' it names is missing; "
        "its material is drawn without it"
    )
    [node] = scene.nodes
    assert node.albedo is None and node.material.color == (0.5, 0.25, 0.125)


def test_an_obj_whose_mtl_is_missing_is_drawn_in_the_object_material(tmp_path):
    (tmp_path / "m.obj").write_text("mtllib my mat.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl a\nf 1 2 3\n")
    said, scene = warned(tmp_path, "m.obj", ", material: {color: [0.1, 0.6, 0.3]}")
    assert said == (
        f"mesh file {tmp_path / 'm.obj'}: the material library 'my mat.mtl' it names is missing; "
        "its materials are drawn as the object's material"
    )
    # not trimesh's stand-in for the material it could not read (grey, with a 2x2 grey texture)
    [node] = scene.nodes
    assert node.material.color == (0.1, 0.6, 0.3) and node.albedo is None and node.material_from == "scene"
    said, scene = warned(tmp_path, "m.obj")
    assert scene.nodes[0].material.color == (0.8, 0.8, 0.8)  # the model's default material


def test_an_mtl_whose_texture_is_missing_keeps_its_colour(tmp_path):
    (tmp_path / "m.obj").write_text("mtllib my mat.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl a\nf 1 2 3\n")
    (tmp_path / "my mat.mtl").write_text("newmtl a\nKd 1 0 0\nmap_Kd wood grain.png\n")
    said, scene = warned(tmp_path, "m.obj")
    assert said == (
        f"mesh file {tmp_path / 'm.obj'}: the texture 'wood grain.png' (map_Kd in my mat.mtl) is missing; "
        "material 'a' is drawn without it"
    )
    [node] = scene.nodes
    assert node.material.color == (1.0, 0.0, 0.0) and node.albedo is None
    (tmp_path / "wood grain.png").write_bytes(png_bytes([1, 2, 3])[:20])  # there, but not an image
    assert error_of(tmp_path, "m.obj").endswith(
        "m.obj: the texture 'wood grain.png' (material 'a') is not a readable image"
    )


def test_a_missing_library_that_arrives_is_read(tmp_path):
    """watch's case: the mesh cache stamps the missing file too, so its arrival reloads the mesh."""
    from lighthouse.scene.resolve import Resources

    res = Resources()
    (tmp_path / "m.obj").write_text("mtllib m.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl a\nf 1 2 3\n")
    _, scene = warned(tmp_path, "m.obj", res=res)
    assert tmp_path / "m.mtl" in scene.files  # watched
    (tmp_path / "m.mtl").write_text("newmtl a\nKd 0 0 1\n")
    scene = resolve(load_scene(tmp_path / "s.yaml"), res)
    assert scene.warnings == () and scene.nodes[0].material.color == (0.0, 0.0, 1.0)


def test_a_truncated_binary_stl(tmp_path):
    data = write_stl(tmp_path / "m.stl", *box_triangles()).read_bytes()
    (tmp_path / "m.stl").write_bytes(data[:300])
    assert error_of(tmp_path, "m.stl").endswith(f"m.stl is truncated: 300 of its {len(data)} bytes")
    (tmp_path / "m.stl").write_bytes(data[:40])
    assert error_of(tmp_path, "m.stl").endswith("m.stl is truncated: 40 bytes, shorter than an STL header")


def test_a_truncated_ply(tmp_path):
    import trimesh

    trimesh.creation.box().export(tmp_path / "m.ply")
    data = (tmp_path / "m.ply").read_bytes()
    (tmp_path / "m.ply").write_bytes(data[: len(data) // 2])
    assert error_of(tmp_path, "m.ply").endswith(
        "m.ply is truncated: its body ends before its first face (its PLY header declares 8 vertices, 12 faces)"
    )


def test_no_faces(tmp_path):
    (tmp_path / "m.obj").write_text("v 0 0 0\nv 1 0 0\n")
    assert error_of(tmp_path, "m.obj") == f"objects[0].mesh: mesh file {tmp_path / 'm.obj'} has no faces"
    glb(tmp_path, mesh={"indices": [0, 0, 0]})
    assert error_of(tmp_path, "m.glb").endswith("has no face of non-zero area")


def test_an_unsupported_format_lists_the_supported(tmp_path):
    assert error_of(tmp_path, "car.fbx") == (
        "objects[0].mesh: unsupported mesh format '.fbx' (mesh files: obj, ply, stl, off, glb, gltf)"
    )


def test_normals_file_on_a_file_without_normals_is_located_at_normals(tmp_path):
    write_stl(tmp_path / "m.stl", *box_triangles())
    assert error_of(tmp_path, "m.stl", ", normals: file") == (
        f"objects[0].normals: mesh file {tmp_path / 'm.stl'} has no normals of its own (normals: file); "
        "use auto, smooth or flat"
    )


@pytest.mark.parametrize("text", ["Expecting", "delimiter", "array element", "Traceback", "Errno"])
def test_no_loader_text_in_any_message(tmp_path, text):
    data = glb(tmp_path).read_bytes()
    (tmp_path / "m.glb").write_bytes(data[:200])
    write_gltf(tmp_path / "n.gltf", [quad()], [{"mesh": 0}], bin_name="TestScene.bin")
    (tmp_path / "TestScene.bin").unlink()
    for mesh in ("m.glb", "n.gltf"):
        assert text not in error_of(tmp_path, mesh)
