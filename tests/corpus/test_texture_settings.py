"""Khronos's TextureSettingsTest (tests/corpus/SOURCES.md) held to its README: "all of the boxes in
the 'Test' column should look very similar to the corresponding box in the 'Sample pass' column
... all green checkmarks, except the two 'clamp' tests, which should be solid green boxes", and
each way to fail it (repeat or mirror where the sampler says otherwise, clamping where it repeats,
a single-sided polygon drawn from behind) shows a red X or a red block in the Test box.

The boxes are found from the file's own JSON, read here by hand (test_khronos_samples.py's
reader): each row's mesh holds the Test quad and the Sample quad side by side, placed by the root
node's matrix (COLLADA's Z up turned to Y up, and x mirrored, so the labels read from -Z)."""

from __future__ import annotations

import numpy as np
import pytest

from tests.corpus.test_khronos_samples import accessor, gltf, ortho, within

NAME = "TextureSettingsTest.gltf"
HEIGHT, SIZE = 10.5, (512, 512)
ROWS = {  # mesh name: what its Test box shows when the file is drawn as written
    "SingleSidedMesh": "check",
    "DoubleSidedMesh": "check",
    "TextureClampMeshS": "block",
    "TextureClampMeshT": "block",
    "TextureRepeatMeshS": "check",
    "TextureRepeatMeshT": "check",
    "TextureMirrorMeshS": "check",
    "TextureMirrorMeshT": "check",
}


def boxes() -> dict[str, tuple[tuple, tuple]]:
    """{mesh name: ((lo, hi) of its Test quad, (lo, hi) of its Sample quad)} in world x and y."""
    d = gltf(NAME)
    root = d["nodes"][0]
    matrix = np.array(root["matrix"], dtype=np.float64).reshape(4, 4).T  # glTF's are column-major
    out = {}
    for child in root["children"]:
        mesh = d["meshes"][d["nodes"][child]["mesh"]]
        if mesh["name"] not in ROWS:
            continue
        p = accessor(d, mesh["primitives"][0]["attributes"]["POSITION"])
        world = (np.c_[p, np.ones(len(p))] @ matrix.T)[:, :3]
        # The two quads of a row lie apart in x: the Test one nearer x = 0 (the labels' side).
        near = np.abs(world[:, 0]) < np.abs(world[:, 0]).mean()
        out[mesh["name"]] = tuple((q[:, :2].min(0), q[:, :2].max(0)) for q in (world[near], world[~near]))
    return out


def colours(img: np.ndarray, inside: np.ndarray) -> dict[str, float]:
    """The fractions of a box's pixels that are red, green and white (linear RGB)."""
    r, g, b = (img[..., k][inside] for k in range(3))
    return {
        "red": float(np.mean((r > 0.3) & (r > 3 * g) & (r > 3 * b))),
        "green": float(np.mean((g > 0.3) & (g > 3 * r) & (g > 3 * b))),
        "white": float(np.mean((r > 0.8) & (g > 0.8) & (b > 0.8))),
    }


def render(session, parts: str = ""):
    # From -Z, where the file faces: the background (a slab at z 0.10 to 0.15) hides it from +Z.
    return ortho(session, NAME, (0.0, -0.58), HEIGHT, SIZE, seen_from=-1, parts=parts)


def test_the_quads_are_found_where_the_rows_are():
    """Eight rows of two 0.9-unit quads, one above the other 0.9 to 1.1 units apart."""
    found = boxes()
    assert set(found) == set(ROWS)
    for test, sample in found.values():
        for lo, hi in (test, sample):
            np.testing.assert_allclose(hi - lo, [0.9, 0.9], atol=1e-5)
    tops = sorted(test[1][1] for test, _ in found.values())
    assert min(np.diff(tops)) > 0.9 and max(np.diff(tops)) < 1.1


@pytest.fixture(scope="module")
def as_written(session):
    return render(session)


@pytest.mark.parametrize("row", list(ROWS))
def test_each_test_box_looks_like_its_sample(as_written, row):
    img, _, xs, ys = as_written
    (test_lo, test_hi), (sample_lo, sample_hi) = boxes()[row]
    test = colours(img, within(xs, ys, test_lo, test_hi, margin=0.05))
    sample = colours(img, within(xs, ys, sample_lo, sample_hi, margin=0.05))
    assert test["red"] == 0.0 and sample["red"] == 0.0  # no X, no red block
    if ROWS[row] == "block":
        assert test["green"] > 0.99 and sample["green"] > 0.99  # solid green
    else:  # a checkmark: green ink on white
        assert 0.1 < test["green"] < 0.5 and test["white"] > 0.4
    # measured: the Test box's fractions within 0.011 (green) and 0.023 (white) of the Sample's,
    # the two a fraction of a pixel apart on the grid; a failed test has none of the green (below)
    for k in ("green", "white"):
        assert abs(test[k] - sample[k]) < 0.03, (k, test, sample)


FAILURES = {  # a setting the README's failure shows: (the row, the parts: override)
    "mirror drawn as repeat": ("TextureMirrorMeshS", "TextureMirrorMeshS: {material: {albedo_wrap: repeat}}"),
    "repeat drawn mirrored": ("TextureRepeatMeshT", "TextureRepeatMeshT: {material: {albedo_wrap: mirror}}"),
    "repeat drawn clamped": ("TextureRepeatMeshS", "TextureRepeatMeshS: {material: {albedo_wrap: clamp}}"),
    "clamp drawn repeated": ("TextureClampMeshS", "TextureClampMeshS: {material: {albedo_wrap: repeat}}"),
    "clamp on the wrong axis": ("TextureClampMeshT", "TextureClampMeshT: {material: {albedo_wrap: [clamp, repeat]}}"),
    "single-sided drawn double": ("SingleSidedMesh", "SingleSidedMesh: {material: {double_sided: true}}"),
}  # fmt: skip


@pytest.mark.parametrize("failure", list(FAILURES))
def test_each_way_to_fail_shows_red_in_its_test_box(session, failure):
    """So the test above can fail: each wrong setting, written in the scene over the file's, puts
    the README's red X (or red block) into its row's Test box, and into no other."""
    row, override = FAILURES[failure]
    img, _, xs, ys = render(session, parts=override)
    found = boxes()
    for name, ((lo, hi), _) in found.items():
        red = colours(img, within(xs, ys, lo, hi, margin=0.05))["red"]
        assert (red > 0.05) if name == row else (red == 0.0), (name, red)
