"""Real third-party files (tests/corpus/SOURCES.md), each with a bare scene: rendered whole and
visible, framed with the documented margin, with nothing on stderr."""

from __future__ import annotations

import io
import json
import struct
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from lighthouse.metrics import erode_mask
from lighthouse.scene import resolve, scene_from_text
from tests.handderived.hand import srgb_decode

FILES = Path(__file__).parent / "files"
MESHES = [
    "CesiumMilkTruck.glb",
    "BoxTextured.glb",
    "TestScene.gltf",
    "cubevc.glb",
    "fuze.obj",
    "fuze.ply",
    "bunny.ply",
    "featuretype.STL",
    "counter.unitsmm.STL",
    "ADIS16480.STL",
]
W, H = 160, 120


def bare(name: str, extra: str = "") -> str:
    return f"objects: [{{mesh: '{FILES / name}'{extra}}}]\nrender: {{size: [{W}, {H}]}}"


def coverage(session, text: str) -> np.ndarray:
    session.render(resolve(scene_from_text(text)))  # the test session keeps coverage
    return session.frame.coverage > 0


def test_every_file_in_the_corpus_is_listed_with_its_source():
    listed = (Path(__file__).parent / "SOURCES.md").read_text()
    for f in FILES.iterdir():
        assert f"`{f.name}`" in listed, f.name
    assert set(MESHES) <= {f.name for f in FILES.iterdir()}


@pytest.mark.parametrize("name", MESHES)
def test_a_bare_scene_frames_the_file_whole_with_a_ten_percent_margin(session, name):
    """The covered pixels reach 90% of the way from the centre to the nearest edge the fit was tight
    on (to 2 pixels), and no further on any side; widening the fitted clip planes a hundredfold each way uncovers
    no pixel more (nothing was clipped)."""
    scene = resolve(scene_from_text(bare(name)))
    assert not scene.warnings, scene.warnings
    covered = coverage(session, bare(name))
    rows, cols = np.nonzero(covered)
    assert len(rows) > 0.05 * W * H, f"{name}: {len(rows)} pixels"
    # How far the covered pixels reach from the image's centre towards each edge, as a share of
    # the half-width or half-height: at most 0.9, and 0.9 on the side the fit was tight on.
    reach = [(W / 2 - cols.min()) / (W / 2), (cols.max() + 1 - W / 2) / (W / 2)]
    reach += [(H / 2 - rows.min()) / (H / 2), (rows.max() + 1 - H / 2) / (H / 2)]
    assert max(reach) <= 0.9 + 1 / (H / 2), (name, reach)
    # TestScene's extreme vertices are the corners of a floor seen almost edge-on: a sliver under a
    # pixel thick there, so its coverage stops 3 pixels short.
    short = 4 if name == "TestScene.gltf" else 2
    assert max(reach) >= 0.9 - short / (H / 2), (name, reach)
    v = scene.view
    camera = f"{{position: {v.position.tolist()}, target: {v.target.tolist()}, near: {v.near / 100}, far: {v.far * 100}}}"
    widened = coverage(session, f"camera: {camera}\n" + bare(name))
    assert (widened & ~covered).sum() == 0, f"{name}: {(widened & ~covered).sum()} pixels clipped"


def test_rendering_the_corpus_prints_nothing_on_stderr(tmp_path):
    scenes = []
    for name in MESHES:
        path = tmp_path / f"{name.replace('.', '_')}.yaml"
        path.write_text(bare(name))
        scenes.append(str(path))
    r = subprocess.run(
        [sys.executable, "-m", "lighthouse", "render", *scenes, "-o", str(tmp_path / "out")],
        capture_output=True,
        text=True,
        timeout=600,
    )
    assert r.returncode == 0 and r.stderr == "", r.stderr
    assert len(r.stdout.split()) == len(MESHES)


# -- their own colours, and flat faces flat. A directional light along the view (-Z) and Lambert:
# a pixel is albedo * N.L, so a render divided by one with the albedo replaced is the albedo.
LIT = "lights: [{type: directional, direction: [0, 0, -1]}]\nshading: {model: lambert}\n"


def lit(session, name: str, extra: str = "", size=(200, 150)) -> tuple[np.ndarray, np.ndarray]:
    text = f"objects: [{{mesh: '{FILES / name}'{extra}}}]\n{LIT}render: {{size: {list(size)}}}"
    img = session.render(resolve(scene_from_text(text)))[..., :3].astype(np.float64)
    return img, session.frame.coverage > 0.999


def glb_chunks(path: Path) -> tuple[dict, bytes]:
    """A GLB's JSON and binary chunks (12-byte header; each chunk: length, type, data), read here by hand."""
    data = path.read_bytes()
    (length,) = struct.unpack("<I", data[12:16])
    gltf = json.loads(data[20 : 20 + length])
    return gltf, data[20 + length + 8 :]


def glb_json(path: Path) -> dict:
    return glb_chunks(path)[0]


def test_a_textured_glb_shows_its_texture_on_the_face_that_maps_all_of_it(session):
    """BoxTextured's +Z face maps the whole texture once (u in [5, 6], repeat): seen head-on and lit
    by N.L = 1, the face's mean colour is the texture's mean in linear light (mipmapped, to 0.02)."""
    gltf, binary = glb_chunks(FILES / "BoxTextured.glb")
    assert gltf["samplers"][0].get("wrapS", 10497) == 10497  # REPEAT: u in [5, 6] is the whole image
    view = gltf["bufferViews"][gltf["images"][0]["bufferView"]]
    start = view.get("byteOffset", 0)
    png = Image.open(io.BytesIO(binary[start : start + view["byteLength"]])).convert("RGB")
    expected = srgb_decode(np.asarray(png, dtype=np.float64))  # 8-bit codes in, linear out
    img, covered = lit(session, "BoxTextured.glb", size=(240, 240))
    face = erode_mask(covered, 3)
    np.testing.assert_allclose(img[face].mean(axis=0), expected.reshape(-1, 3).mean(axis=0), atol=0.02)
    assert img[face].std(axis=0).max() > 0.1  # a picture, not a flat colour


@pytest.mark.parametrize(
    ("part", "material"), [("Cesium_Milk_Truck_1", "glass"), ("Cesium_Milk_Truck_2", "window_trim")]
)
def test_each_part_of_the_truck_keeps_its_own_base_colour_factor(session, part, material):
    """The part's pixels in the file's colours divided by the same with that part's colour set to
    white: the base colour factor of its material in the file's JSON, to 1e-3 (the JSON is read
    here; trimesh would round it to 8 bits)."""
    gltf = glb_json(FILES / "CesiumMilkTruck.glb")
    factor = next(m for m in gltf["materials"] if m["name"] == material)["pbrMetallicRoughness"][
        "baseColorFactor"
    ]
    base, _ = lit(session, "CesiumMilkTruck.glb", ", name: truck")
    white, _ = lit(
        session,
        "CesiumMilkTruck.glb",
        f", name: truck, parts: {{{part}: {{material: {{color: [1, 1, 1]}}}}}}",
    )
    mask = np.abs(white - base).max(axis=-1) > 1e-3
    assert mask.sum() > 200, mask.sum()
    ratio = base[mask].sum(axis=0) / white[mask].sum(axis=0)
    np.testing.assert_allclose(ratio, factor[:3], atol=1e-3)


def test_a_glb_with_vertex_colours_is_drawn_in_them(session):
    """cubevc.glb's COLOR_0 is magenta (1, 0, 1) at every vertex: under Lambert green is 0 and red
    equals blue everywhere (the default grey would give three equal channels)."""
    img, covered = lit(session, "cubevc.glb", ", rotate: [30, 40, 0]")
    px = img[covered]
    assert px[:, 0].min() > 0.05 and np.abs(px[:, 1]).max() < 1e-6
    np.testing.assert_allclose(px[:, 0], px[:, 2], rtol=1e-5)


@pytest.mark.parametrize("name", ["fuze.obj", "fuze.ply"])
def test_the_bottle_is_red_from_its_mtl_texture_or_its_vertex_colours(session, name):
    """The same bottle as OBJ with `.mtl` and `map_Kd fuze uv.jpg` (a name with a space) and as PLY
    with vertex colours, stood upright: divided by the OBJ drawn white (albedo_map: null turns the
    file's texture off), the albedo is red, far from the default grey: red over 3x green and blue."""
    upright = ", rotate: [-90, 0, 0]"
    img, covered = lit(session, name, upright)
    white, covered_white = lit(
        session, "fuze.obj", upright + ", material: {albedo_map: null, color: [1, 1, 1]}"
    )
    assert (covered == covered_white).all()
    albedo = img[covered].sum(axis=0) / white[covered].sum(axis=0)
    assert albedo[0] > 3 * albedo[1] and albedo[0] > 3 * albedo[2], albedo
    assert np.allclose(white[covered][:, 0], white[covered][:, 2])  # the white one really is grey


def flat_share(session, name: str, normals: str) -> float:
    """Share of covered pixels within one 8-bit step of the per-face render (one normal per face)."""
    light = "lights: [{type: directional, direction: [-1, -2, -3]}]\nshading: {model: lambert}\n"
    out = []
    for extra in (", shading: {precision: face}", f", normals: {normals}"):
        text = f"objects: [{{mesh: '{FILES / name}'{extra}}}]\n{light}render: {{size: [200, 150]}}"
        out.append(session.render(resolve(scene_from_text(text)))[..., :3])
    covered = session.frame.coverage > 0.999
    return float((np.abs(out[1] - out[0]).max(axis=-1)[covered] * 255 <= 1).mean())


@pytest.mark.parametrize("name", ["featuretype.STL", "counter.unitsmm.STL", "ADIS16480.STL"])
def test_cad_parts_keep_their_flat_faces_flat(session, name):
    """A CAD part is mostly planes: per fragment, with the default normals, at least 95% of its
    pixels match the per-face render to a step (measured 97-100%). Smoothing across its creases
    (normals: smooth, what trimesh's averaged normals did) fails this: measured 3-75%."""
    assert flat_share(session, name, "auto") >= 0.95
    assert flat_share(session, name, "smooth") < 0.8


def test_a_scanned_mesh_stays_smooth(session):
    """The bunny is a scan: no two faces are coplanar, and its default normals are smooth, so
    per fragment it is not the faceted image (measured 14% of pixels within a step of it)."""
    assert flat_share(session, "bunny.ply", "auto") < 0.5
