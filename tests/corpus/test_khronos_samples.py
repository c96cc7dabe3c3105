"""Khronos glTF sample models (tests/corpus/SOURCES.md), each held to what its own README says it
shows. The expected values are read here from the file's JSON with NumPy and base64 (a reader of
a few lines, sharing nothing with lighthouse's), never from lighthouse's own output.

The renders are orthographic and lit by one directional light along the view under Lambert, so
a pixel of a face seen head-on is its albedo (N.L = 1, no ambient term) at a point the pixel's
centre gives in world units."""

from __future__ import annotations

import base64
import io
import json
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from lighthouse.scene import resolve, scene_from_text
from tests.handderived.hand import srgb_decode
from tests.helpers import STEP, assert_close, run_cli

FILES = Path(__file__).parent / "files"
DTYPES = {5120: "i1", 5121: "u1", 5122: "<i2", 5123: "<u2", 5125: "<u4", 5126: "<f4"}
WIDTHS = {"SCALAR": 1, "VEC2": 2, "VEC3": 3, "VEC4": 4}


# -- the file read by hand: its JSON, its data: URIs and its accessors (byteStride and sparse)
def gltf(name: str) -> dict:
    return json.loads((FILES / name).read_text())


def data_uri(uri: str) -> bytes:
    return base64.b64decode(uri.split(",", 1)[1])


def elements(d: dict, view: int, offset: int, count: int, comp: int, n: int) -> np.ndarray:
    v = d["bufferViews"][view]
    data = data_uri(d["buffers"][v["buffer"]]["uri"])
    item = np.dtype(DTYPES[comp]).itemsize
    stride = v.get("byteStride", item * n)
    return np.ndarray((count, n), DTYPES[comp], data, v.get("byteOffset", 0) + offset, (stride, item))


def accessor(d: dict, k: int) -> np.ndarray:
    """(count, n) float64 of accessors[k] (the float and index accessors these files hold)."""
    a = d["accessors"][k]
    n, comp = WIDTHS[a["type"]], a["componentType"]
    out = elements(d, a["bufferView"], a.get("byteOffset", 0), a["count"], comp, n).astype(np.float64)
    if "sparse" in a:
        s, i = a["sparse"], a["sparse"]["indices"]
        where = elements(d, i["bufferView"], i.get("byteOffset", 0), s["count"], i["componentType"], 1)
        out[where[:, 0].astype(np.int64)] = elements(
            d, s["values"]["bufferView"], s["values"].get("byteOffset", 0), s["count"], comp, n
        )
    return out


def primitive(d: dict, node: int) -> dict:
    return d["meshes"][d["nodes"][node]["mesh"]]["primitives"][0]


# -- lighthouse: the resolved parts of a bare scene, and orthographic renders
def parts(name: str) -> dict:
    scene = resolve(scene_from_text(f"objects: [{{mesh: '{FILES / name}'}}]"))
    assert not scene.warnings, scene.warnings
    return {node.part: node for node in scene.nodes}


def ortho(session, name: str, centre, height: float, size, seen_from: int = 1, parts: str = ""):
    """The file seen head-on along -Z (seen_from 1, from +Z) or +Z (-1, from -Z), orthographic
    ``height`` world units tall about ``centre``, ``parts`` the object's parts: mapping's entries
    (YAML, none by default): (image, coverage, xs, ys), xs and ys the world coordinates of each
    pixel's centre (row 0 at the top)."""
    w, h = size
    cx, cy = centre
    camera = (
        f"{{projection: orthographic, position: [{cx}, {cy}, {5 * seen_from}], target: [{cx}, {cy}, 0], "
        f"height: {height}}}"
    )
    text = (
        f"objects: [{{mesh: '{FILES / name}'{f', parts: {{{parts}}}' if parts else ''}}}]\ncamera: {camera}\n"
        f"lights: [{{type: directional, direction: [0, 0, {-seen_from}]}}]\nshading: {{model: lambert}}\n"
        f"render: {{size: [{w}, {h}]}}"
    )
    img = session.render(resolve(scene_from_text(text))).astype(np.float64)
    across = ((np.arange(w) + 0.5) / w * 2 - 1) * height * w / h / 2  # from the centre, screen right
    down = ((np.arange(h) + 0.5) / h * 2 - 1) * height / 2
    xs, ys = np.meshgrid(cx + seen_from * across, cy - down)  # seen from -Z, screen right is -X
    return img, session.frame.coverage, xs, ys


def within(xs: np.ndarray, ys: np.ndarray, lo, hi, margin: float = 0.0) -> np.ndarray:
    """The pixels whose centres lie inside the rectangle from ``lo`` to ``hi``, ``margin`` in."""
    return (lo[0] + margin < xs) & (xs < hi[0] - margin) & (lo[1] + margin < ys) & (ys < hi[1] - margin)


def pixel_area(height: float, size) -> float:
    return (height / size[1]) ** 2


# -- BoxVertexColors: "The color of each vertex is given by the RGB colors that are defined by
# the vertex coordinates ... the vertex at (1,1,1) is white."
def test_the_vertex_colours_of_the_box_are_its_vertex_coordinates():
    """The file's COLOR_0 equals its POSITION at each of the 24 vertices (the README's rule, read
    from the JSON), and lighthouse's part carries exactly those linear colours at those positions."""
    d = gltf("BoxVertexColors.gltf")
    attrs = d["meshes"][0]["primitives"][0]["attributes"]
    positions, colors = accessor(d, attrs["POSITION"]), accessor(d, attrs["COLOR_0"])
    assert positions.shape == colors.shape == (24, 3)
    np.testing.assert_array_equal(colors, positions)
    [node] = parts("BoxVertexColors.gltf").values()
    expected = np.unique(np.hstack([positions, colors]), axis=0)
    actual = np.unique(np.hstack([node.mesh.positions, node.mesh.colors]).astype(np.float64), axis=0)
    np.testing.assert_array_equal(actual, expected)


def test_the_box_face_is_drawn_in_its_interpolated_linear_vertex_colours(session):
    """The z = 1 face seen head-on: each pixel is COLOR_0 interpolated to the point it shows (the
    affine map of the face's four vertices, fitted here from the JSON: (x, y, 1)), to a hundredth
    of an 8-bit step (measured 1.5e-8: the linear value itself, no 8-bit step between). The file's
    colours are 0 and 1 only, which an sRGB decoding would leave as they are: the mid-grey case is
    tests/scene/test_gltf_read.py's."""
    d = gltf("BoxVertexColors.gltf")
    attrs = d["meshes"][0]["primitives"][0]["attributes"]
    positions, colors = accessor(d, attrs["POSITION"]), accessor(d, attrs["COLOR_0"])
    front = accessor(d, attrs["NORMAL"])[:, 2] == 1  # the face's own four vertices
    assert front.sum() == 4 and (positions[front, 2] == 1).all()
    fit = np.column_stack([positions[front, :2], np.ones(4)])
    affine = np.linalg.lstsq(fit, colors[front], rcond=None)[0]
    size = (96, 96)
    img, coverage, xs, ys = ortho(session, "BoxVertexColors.gltf", (0.5, 0.5), 1.5, size)
    face = within(xs, ys, (0, 0), (1, 1))
    assert ((coverage > 0.999) == face).all()  # exactly the unit square, nothing of the sides
    expected = np.ones((*size[::-1], 4))
    expected[..., :3] = np.stack([xs, ys, np.ones_like(xs)], -1) @ affine
    assert_close(
        "BoxVertexColors-front", img, expected, face, rmse=STEP / 100, frac=0.0, pixel_tol=STEP / 100
    )


# -- TextureCoordinateTest: "the accessor named TopLeft_TEXCOORD_0 shows that the upper-left portion
# of the texture image is represented by texture coordinates ranging from roughly 0.0 to roughly 0.4"
CORNERS = ["TopLeft", "TopRight", "BottomLeft", "BottomRight"]


def test_the_top_left_texture_coordinates_are_the_readme_s():
    """The README's quote of the file, as the file has it: TopLeft_TEXCOORD_0 spans 0 to 0.4."""
    d = gltf("TextureCoordinateTest.gltf")
    a = next(a for a in d["accessors"] if a.get("name") == "TopLeft_TEXCOORD_0")
    uv = accessor(d, d["accessors"].index(a))
    np.testing.assert_allclose(uv.min(axis=0), [0, 0], atol=1e-6)
    np.testing.assert_allclose(uv.max(axis=0), [0.4, 0.4], atol=1e-6)


def box_mean(texture: np.ndarray, u, v, du: float, dv: float) -> np.ndarray:
    """(n, 3): the mean of ``texture`` over each du x dv footprint centred at (u, v) (v down from
    the image's top row), from a summed-area table read bilinearly at the footprint's corners."""
    h, w, _ = texture.shape
    table = np.zeros((h + 1, w + 1, 3))
    table[1:, 1:] = texture.cumsum(axis=0).cumsum(axis=1)

    def at(uu, vv):
        x, y = np.clip(uu * w, 0, w), np.clip(vv * h, 0, h)
        i, j = np.minimum(y.astype(int), h - 1), np.minimum(x.astype(int), w - 1)
        fy, fx = (y - i)[:, None], (x - j)[:, None]
        top = table[i, j] * (1 - fx) + table[i, j + 1] * fx
        return top * (1 - fy) + (table[i + 1, j] * (1 - fx) + table[i + 1, j + 1] * fx) * fy

    su, sv = du / 2, dv / 2
    total = at(u + su, v + sv) - at(u - su, v + sv) - at(u + su, v - sv) + at(u - su, v - sv)
    return total / (du * w * dv * h)


def ink_centroid(ink: np.ndarray, across: np.ndarray, down: np.ndarray) -> np.ndarray:
    """Where the dark marks sit, as (across, down) fractions of the square holding them."""
    w = np.clip(ink, 0, 1)
    return np.array([(w * across).sum(), (w * down).sum()]) / w.sum()


@pytest.fixture(scope="module")
def texture_coordinate_view(session):
    """The four textured quads seen from -Z, the side they face (their normals and winding: -Z),
    where the node at +X, +Y is on the viewer's upper left."""
    return ortho(session, "TextureCoordinateTest.gltf", (0, 0), 2.6, (640, 640), seen_from=-1)


@pytest.mark.parametrize("corner", CORNERS)
def test_each_quad_shows_its_own_corner_of_the_texture(texture_coordinate_view, corner):
    """The node named for a corner sits at that corner of the view, and shows that corner of the
    image (glTF's v runs down from its top row): the dark marks it draws (the checker border and
    the label) centre where they centre in the part of the image its TEXCOORD_0 spans, to 0.002 of
    the quad (measured 5e-4), in its named corner. Its mean colour is its baseColorFactor times
    that part's mean in linear light, to 0.01 (measured 0.001). Pixel by pixel it is that factor
    times the image averaged over the pixel's footprint: within 3 steps RMS and at most 0.1% of
    pixels off by over 64 steps (measured 1.2-1.5 steps and none). The view is 640 pixels, where
    the texture is magnified (bilinear): the file's minFilter, NEAREST_MIPMAP_LINEAR, drawn as it
    asks, put 9.6 steps RMS into a 160-pixel view, its thin borders aliased by one texel a level.
    (At 160 pixels, read trilinear, drawn with v upwards it was 15-21 steps and 4%: the corners'
    checker borders mirror each other, so only the labels tell.)"""
    d = gltf("TextureCoordinateTest.gltf")
    node = next(i for i, n in enumerate(d["nodes"]) if n.get("name") == f"{corner}Node")
    prim = primitive(d, node)
    positions = accessor(d, prim["attributes"]["POSITION"])
    uv = accessor(d, prim["attributes"]["TEXCOORD_0"])
    factor = np.array(d["materials"][prim["material"]]["pbrMetallicRoughness"]["baseColorFactor"][:3])
    image = d["images"][d["textures"][0]["source"]]
    texture = srgb_decode(
        np.asarray(Image.open(io.BytesIO(data_uri(image["uri"]))).convert("RGB"), np.float64)
    )
    img, _, xs, ys = texture_coordinate_view
    (x0, y0), (x1, y1) = positions[:, :2].min(axis=0), positions[:, :2].max(axis=0)
    quad = within(xs, ys, (x0, y0), (x1, y1))
    rows, cols = np.nonzero(quad)
    top, left = rows.mean() < len(xs) / 2, cols.mean() < len(xs[0]) / 2
    assert (top, left) == (corner.startswith("Top"), corner.endswith("Left")), (rows.mean(), cols.mean())
    # The part of the image the quad spans, its rows from the top.
    (u0, v0), (u1, v1) = uv.min(axis=0), uv.max(axis=0)
    th, tw, _ = texture.shape
    region = texture[round(v0 * th) : round(v1 * th), round(u0 * tw) : round(u1 * tw)]
    yy, xx = np.mgrid[0 : len(region), 0 : len(region[0])]
    expected = ink_centroid(1 - region.mean(axis=-1), (xx + 0.5) / len(region[0]), (yy + 0.5) / len(region))
    channel = int(np.argmax(factor))  # a channel the factor keeps whole (1 in each of the four)
    assert factor[channel] == 1
    # Across the quad on screen: from its left edge (its +X edge, seen from -Z), from its top.
    drawn = ink_centroid(
        np.where(quad, 1 - img[..., channel], 0), (x1 - xs) / (x1 - x0), (y1 - ys) / (y1 - y0)
    )
    np.testing.assert_allclose(drawn, expected, atol=0.002)
    assert ((drawn < 0.5) == [left, top]).all(), drawn
    inner = within(xs, ys, (x0, y0), (x1, y1), margin=0.03)
    mean = img[inner][:, :3].mean(axis=0)
    np.testing.assert_allclose(mean, factor * region.reshape(-1, 3).mean(axis=0), atol=0.01)
    # Each pixel's texture coordinates: the affine map of the quad's own four vertices.
    affine = np.linalg.lstsq(np.column_stack([positions[:, :2], np.ones(4)]), uv, rcond=None)[0]
    at = np.column_stack([xs[inner], ys[inner], np.ones(inner.sum())]) @ affine
    du, dv = np.abs(affine[:2]).sum(axis=0) * (ys[0, 0] - ys[1, 0])  # a pixel's footprint in uv
    expected_image = np.zeros_like(img)
    expected_image[..., 3] = 1
    expected_image[inner, :3] = factor * box_mean(texture, at[:, 0], at[:, 1], du, dv)
    assert_close(
        f"TextureCoordinateTest-{corner}",
        img,
        expected_image,
        inner,
        rmse=3 * STEP,
        frac=0.001,
        pixel_tol=64 * STEP,
    )


# -- MeshPrimitiveModes: seven meshes on one regular hexagon, "each mesh primitive has a different
# mode", with the indices its README lists.
README_INDICES = {
    "mesh with TRIANGLES": [0, 1, 2, 0, 2, 3, 0, 3, 4, 0, 4, 5, 0, 5, 6, 0, 6, 1],
    "mesh with GL_TRIANGLE_STRIP": [2, 3, 1, 4, 6, 5],
    "mesh with GL_TRIANGLE_FAN": [0, 1, 2, 3, 4, 5, 6, 1],
}
# The triangles glTF 2.0 (3.7.2.1) makes of them, worked by hand: a strip's triangle i is
# (p_i, p_{i+1+i%2}, p_{i+2-i%2}), keeping every other one's winding; a fan's (p_{i+1}, p_{i+2}, p_0).
SPEC_TRIANGLES = {
    "mesh with TRIANGLES": [(0, 1, 2), (0, 2, 3), (0, 3, 4), (0, 4, 5), (0, 5, 6), (0, 6, 1)],
    "mesh with GL_TRIANGLE_STRIP": [(2, 3, 1), (3, 4, 1), (1, 4, 6), (4, 5, 6)],
    "mesh with GL_TRIANGLE_FAN": [(1, 2, 0), (2, 3, 0), (3, 4, 0), (4, 5, 0), (5, 6, 0), (6, 1, 0)],
}


def corners(triangles: np.ndarray) -> set[tuple]:
    """Each (3, 3) triangle as a tuple of its corners, turned to start at its least corner: the
    same triangle with the same winding gives the same tuple, the flipped one another."""
    out = set()
    for t in np.round(triangles, 6):
        k = min(range(3), key=lambda j: tuple(t[j]))
        out.add(tuple(map(tuple, np.roll(t, -k, axis=0))))
    return out


def test_the_triangle_modes_are_triangulated_with_the_spec_s_orders_and_winding():
    """The three meshes of triangles are the parts drawn (lighthouse draws no points or lines), each
    the triangles the spec makes of the README's indices, with their winding: every one
    counter-clockwise seen from +Z, the hexagon's front."""
    d = gltf("MeshPrimitiveModes.gltf")
    by_name = {m["name"]: m["primitives"][0] for m in d["meshes"]}
    drawn = parts("MeshPrimitiveModes.gltf")
    assert set(drawn) == set(SPEC_TRIANGLES)
    for name, triangles in SPEC_TRIANGLES.items():
        prim = by_name[name]
        assert accessor(d, prim["indices"])[:, 0].astype(int).tolist() == README_INDICES[name]
        hexagon = accessor(d, prim["attributes"]["POSITION"])
        expected = hexagon[np.array(triangles)]
        e1, e2 = expected[:, 1] - expected[:, 0], expected[:, 2] - expected[:, 0]
        assert (np.cross(e1, e2)[:, 2] > 0).all(), name
        mesh = drawn[name].mesh
        assert corners(mesh.positions[mesh.faces].astype(np.float64)) == corners(expected), name


def test_the_strip_and_the_fan_cover_the_same_hexagon_as_the_triangles(session):
    """Seen from +Z, each of the three bottom-row meshes covers the regular hexagon of the file's
    positions, 3 sqrt(3) / 2 r^2 (r its circumradius, read from the JSON), to 2% (measured 0.7%)."""
    d = gltf("MeshPrimitiveModes.gltf")
    hexagon = accessor(d, d["meshes"][4]["primitives"][0]["attributes"]["POSITION"])
    r = np.linalg.norm(hexagon[1:], axis=1)
    np.testing.assert_allclose(r, 1, atol=1e-4)  # six corners about the centre vertex 0
    size, height = (240, 80), 2.5
    _, coverage, xs, _ = ortho(session, "MeshPrimitiveModes.gltf", (0, -3), height, size)
    for name in SPEC_TRIANGLES:
        node = d["nodes"][next(i for i, m in enumerate(d["meshes"]) if m["name"] == name)]
        x = node["translation"][0]
        area = coverage[np.abs(xs - x) < 1].sum() * pixel_area(height, size)
        assert area == pytest.approx(3 * np.sqrt(3) / 2 * r.mean() ** 2, rel=0.02), name


# -- SimpleSparseAccessor: a strip of 14 vertices whose sparse accessor substitutes three of them.
def test_the_sparse_substitutions_raise_three_vertices_of_the_strip(session):
    """The positions are the base accessor's with the sparse indices' elements replaced (read here),
    their bounds the accessor's min and max as the JSON writes them ([0, 0, 0] to [6, 4, 0], which
    the spec makes the substituted values'); drawn from +Z they cover the substituted strip's area
    (12 units: every triangle counter-clockwise, so none folds over another), to 2% (measured
    0.9%), where the base alone is 6."""
    d = gltf("SimpleSparseAccessor.gltf")
    prim = d["meshes"][0]["primitives"][0]
    k = prim["attributes"]["POSITION"]
    a = d["accessors"][k]
    substituted = accessor(d, k)
    base = elements(d, a["bufferView"], 0, a["count"], 5126, 3).astype(np.float64)
    changed = np.flatnonzero((substituted != base).any(axis=1))
    assert len(changed) == a["sparse"]["count"] == 3
    np.testing.assert_array_equal(substituted.min(axis=0), a["min"])
    np.testing.assert_array_equal(substituted.max(axis=0), a["max"])
    [node] = parts("SimpleSparseAccessor.gltf").values()
    np.testing.assert_array_equal(
        np.unique(node.mesh.positions.astype(np.float64), axis=0), np.unique(substituted, axis=0)
    )
    t = substituted[accessor(d, prim["indices"]).astype(int).reshape(-1, 3)]
    signed = np.cross(t[:, 1] - t[:, 0], t[:, 2] - t[:, 0])[:, 2] / 2
    assert (signed > 0).all()
    assert signed.sum() == pytest.approx(12) and base[:, 1].max() == 1  # the base: a 6 x 1 strip
    size, height = (160, 128), 5.6
    _, coverage, _, _ = ortho(session, "SimpleSparseAccessor.gltf", (3, 2), height, size)
    assert coverage.sum() * pixel_area(height, size) == pytest.approx(signed.sum(), rel=0.02)


# -- MultipleScenes: "The default scene is set to 1 by the scene property, so viewers should
# initially show the scene containing the square."
def test_the_default_scene_draws_the_square_not_the_triangle(session):
    """One part, the mesh of scene 1's node (its positions read here), two triangles; drawn from +Z
    it covers the unit square, 1 unit to 2% (measured 0%; the first scene's triangle would cover
    0.5)."""
    d = gltf("MultipleScenes.gltf")
    assert d["scene"] == 1
    [shown] = d["scenes"][1]["nodes"]
    square = accessor(d, primitive(d, shown)["attributes"]["POSITION"])
    [node] = parts("MultipleScenes.gltf").values()
    assert node.mesh.triangles == 2
    np.testing.assert_array_equal(np.unique(node.mesh.positions, axis=0), np.unique(square, axis=0))
    size, height = (96, 96), 1.5
    _, coverage, _, _ = ortho(session, "MultipleScenes.gltf", (0.5, 0.5), height, size)
    assert coverage.sum() * pixel_area(height, size) == pytest.approx(1.0, rel=0.02)


# -- SimpleMeshes: "two nodes, both containing the same mesh ... but without a material"
def test_two_nodes_draw_one_mesh_twice_in_the_spec_s_default_material(session):
    """Two parts with one mesh's triangles, the second placed by its node's translation (read here);
    without a material each is the spec's default one, base colour 1: lit head-on, every covered
    pixel is 1 in each channel (lighthouse's own default colour is 0.8), to 1e-6 (measured 0), and
    the two triangles cover 2 x 0.5 units to 2% (measured 0.6%)."""
    d = gltf("SimpleMeshes.gltf")
    assert all("material" not in m["primitives"][0] for m in d["meshes"])
    drawn = sorted(parts("SimpleMeshes.gltf").values(), key=lambda n: n.matrix[0, 3])
    assert len(drawn) == 2 and drawn[0].mesh is drawn[1].mesh
    offset = drawn[1].matrix[:3, 3] - drawn[0].matrix[:3, 3]
    np.testing.assert_array_equal(offset, d["nodes"][1]["translation"])
    assert all(n.material.color == (1.0, 1.0, 1.0) for n in drawn)
    size, height = (128, 64), 1.2
    img, coverage, _, _ = ortho(session, "SimpleMeshes.gltf", (1, 0.5), height, size)
    np.testing.assert_allclose(img[coverage > 0.999][:, :3], 1.0, atol=1e-6)
    assert coverage.sum() * pixel_area(height, size) == pytest.approx(1.0, rel=0.02)


KHRONOS = [
    "BoxVertexColors.gltf",
    "TextureCoordinateTest.gltf",
    "MeshPrimitiveModes.gltf",
    "SimpleSparseAccessor.gltf",
    "MultipleScenes.gltf",
    "SimpleMeshes.gltf",
    "TextureSettingsTest.gltf",
]


def test_the_samples_render_under_strict_with_nothing_on_stderr(tmp_path, capsys):
    """``lighthouse render --strict`` of a bare scene of each sample, in this process: every image
    written, and nothing the files hold (an unreadable texture, a missing part) warned of."""
    scenes = [tmp_path / f"{Path(name).stem}.yaml" for name in KHRONOS]
    for scene, name in zip(scenes, KHRONOS, strict=True):
        scene.write_text(f"objects: [{{mesh: '{FILES / name}'}}]\nrender: {{size: [64, 48]}}")
    assert run_cli("render", "--strict", *map(str, scenes), "-o", str(tmp_path / "out")) == 0
    out, err = capsys.readouterr()
    assert err == "", err
    assert len(out.split()) == len(KHRONOS)
