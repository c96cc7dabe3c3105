"""Each bound of lighthouse/limits.py at its value and just past it."""

from __future__ import annotations

import os
import time

import pytest

from lighthouse import limits
from lighthouse.errors import SceneError
from lighthouse.scene import scene_from_text
from lighthouse.scene.source import parse_yaml, read_yaml
from tests.hostile.test_files import png_header

SPHERE = "objects: [{mesh: sphere}]\n"


def nested(depth: int) -> str:
    return "x: " + "[" * (depth - 1) + "]" * (depth - 1)  # the mapping is the first level


def test_nesting_depth_at_and_past_the_limit():
    parse_yaml(nested(limits.MAX_YAML_DEPTH), "s")
    with pytest.raises(SceneError, match="nested deeper than 64 levels"):
        parse_yaml(nested(limits.MAX_YAML_DEPTH + 1), "s")


def test_value_count_at_and_past_the_limit():
    items = limits.MAX_YAML_NODES - 3  # the mapping, its key and the list are values too
    parse_yaml("x: [" + ",".join("0" * items) + "]", "s")
    with pytest.raises(SceneError, match="more than 100000 values"):
        parse_yaml("x: [" + ",".join("0" * (items + 1)) + "]", "s")


def test_alias_references_at_and_past_the_limit():
    def doc(n: int) -> str:
        return "a: &a 1\nx: [" + ",".join(["*a"] * n) + "]"

    parse_yaml(doc(limits.MAX_YAML_ALIASES), "s")
    with pytest.raises(SceneError, match="more than 10000 alias references"):
        parse_yaml(doc(limits.MAX_YAML_ALIASES + 1), "s")


def test_expanded_aliases_are_counted():
    # 9 references to a list of 20 000: few aliases, but 180 000 values once expanded
    text = "a: &a [" + ",".join("0" * 20_000) + "]\nx: [" + ",".join(["*a"] * 9) + "]"
    with pytest.raises(SceneError, match="once aliases are expanded"):
        parse_yaml(text, "s")


def test_scene_file_size_at_and_past_the_limit(tmp_path):
    at = tmp_path / "at.yaml"
    at.write_bytes(b"x: 1\n" + b" " * (limits.MAX_SCENE_BYTES - 6) + b"\n")
    assert os.path.getsize(at) == limits.MAX_SCENE_BYTES
    read_yaml(at)
    past = tmp_path / "past.yaml"
    past.write_bytes(at.read_bytes() + b" ")
    with pytest.raises(SceneError, match="over the limit of 16777216"):
        read_yaml(past)


def test_string_length_at_and_past_the_limit():
    scene_from_text("objects: [{mesh: sphere, name: " + "n" * limits.MAX_PATH_CHARS + "}]")
    with pytest.raises(SceneError, match=r"objects\[0\].name: 4097 characters, over the limit of 4096"):
        scene_from_text("objects: [{mesh: sphere, name: " + "n" * (limits.MAX_PATH_CHARS + 1) + "}]")


def test_float32_range_at_and_past_the_limit():
    scene_from_text(f"objects: [{{mesh: sphere, translate: [{limits.FLOAT32_MAX!r}, 0, 0]}}]")
    with pytest.raises(SceneError, match=r"translate\[0\]: .* beyond float32"):
        scene_from_text(f"objects: [{{mesh: sphere, translate: [{limits.FLOAT32_MAX * 1.0001!r}, 0, 0]}}]")


def test_image_pixel_budget_at_and_past_the_limit(tmp_path):
    from lighthouse.scene.images import open_image

    side = int(limits.MAX_IMAGE_PIXELS**0.5)
    png_header(tmp_path / "at.png", side, side)
    with open_image(tmp_path / "at.png", "at.png") as im:  # opened: its pixels would be decoded next
        assert im.size == (side, side)
    png_header(tmp_path / "past.png", side, side + 1)
    with (
        pytest.raises(SceneError, match="over the limit of 67108864"),
        open_image(tmp_path / "past.png", "p"),
    ):
        pass


def test_render_memory_at_and_past_the_budget():
    # 4 samples: 132 bytes a pixel; the largest square under 4 GiB, and one pixel wider
    side = int((limits.MAX_RENDER_BYTES / limits.render_bytes(1, 1, 4)) ** 0.5)
    scene_from_text(f"render: {{size: [{side}, {side}], samples: 4}}\n" + SPHERE)
    with pytest.raises(SceneError, match=r"render\.size: .* over the limit of 4 GiB"):
        scene_from_text(f"render: {{size: [{side + 200}, {side}], samples: 4}}\n" + SPHERE)


def test_a_comparison_keeps_its_cells_within_the_sheet_budget(tmp_path, session):
    """Every cell is kept until the sheet is drawn, reduced as soon as it renders: 6 bytes a pixel
    for a PNG sheet (its 8-bit tile and its place on the sheet), 2 more with --diff, 3 more with the
    reference; 32 for an EXR sheet (the floats). Worked out here: 4 GiB / 6 bytes is 715 827 882
    pixels, so 10 922 cells of 256x256 fit and 10 923 do not; past it, compare refuses before any
    cell renders (a 900-cell grid of 512x512 took 6.4 GB when every cell kept its floats)."""
    from lighthouse.jobs.sweep import sweep

    per_cell = 256 * 256
    fit = (4 * 2**30) // (6 * per_cell)
    assert fit == 10922
    assert limits.sheet_problem([(256, 256)] * fit, False, False) is None
    assert "over the limit of 4 GiB" in limits.sheet_problem([(256, 256)] * (fit + 1), False, False)
    assert limits.sheet_problem([(256, 256)] * (4 * 2**30 // (11 * per_cell) + 1), True, True)
    exr_fit = (4 * 2**30) // (32 * per_cell)
    assert limits.sheet_problem([(256, 256)] * exr_fit, False, False, floats=True) is None
    assert limits.sheet_problem([(256, 256)] * (exr_fit + 1), False, False, floats=True)
    scene = tmp_path / "s.yaml"
    scene.write_text("objects: [{mesh: sphere}]\nrender: {size: [4096, 4096]}\n")
    values = ",".join(
        str(round(0.1 + k / 100, 2)) for k in range(12)
    )  # 12 cells of 16.8 Mpx as floats: 6 GiB
    start = time.perf_counter()
    with pytest.raises(SceneError, match=r"^--vary: 12 cells need about 6\.0 GiB kept for the sheet"):
        sweep(session, scene, [f"objects[0].material.ks={values}"], [], False, False, None)
    assert time.perf_counter() - start < 10  # refused from the loaded scenes, nothing rendered


def test_samples_must_be_a_power_of_two():
    scene_from_text("render: {samples: 4}\n" + SPHERE)
    with pytest.raises(SceneError, match=r"render\.samples: 3 is not a power of two"):
        scene_from_text("render: {samples: 3}\n" + SPHERE)


def _chain_seconds(n: int) -> tuple[float, float]:
    """(the parent check's, the world matrices') seconds for a chain of ``n`` objects, each link
    its own transform (nothing shared); the best of three, against a loaded machine's noise."""
    from lighthouse.scene.model import Object, Scene
    from lighthouse.scene.resolve import _world_matrices
    from lighthouse.scene.source import Source
    from lighthouse.scene.validate import _check_objects

    objects = [Object(name="o0")] + [
        Object(name=f"o{i}", parent=f"o{i - 1}", translate=(1e-6 * i, 0.0, 0.0), rotate=(0.0, 1e-3 * i, 0.0))
        for i in range(1, n)
    ]
    scene, names = Scene(objects=objects), {f"o{i}": i for i in range(n)}
    checked = composed = float("inf")
    for _ in range(3):
        start = time.perf_counter()
        _check_objects(scene, Source("s"), names)
        checked = min(checked, time.perf_counter() - start)
        start = time.perf_counter()
        matrices = _world_matrices(scene, names, Source("s"))
        composed = min(composed, time.perf_counter() - start)
    assert len(matrices) == n
    return checked, composed


def test_a_parent_chain_of_100000_is_checked_in_linear_time():
    """Before: 2000 parents took 19 s (a cubic cycle check) and the world matrices recursed. Timed
    as a ratio in one run (a chain ten times longer), never as seconds: linear work takes about
    10x (measured 12.8x for the check, 10.9x for the matrices, under load); a quadratic step would
    take 100x."""
    short, long = _chain_seconds(10_000), _chain_seconds(100_000)
    ratios = [b / max(a, 1e-6) for a, b in zip(short, long, strict=True)]
    assert all(r < 30 for r in ratios), ratios


def test_a_cycle_in_a_long_chain_is_still_named():
    from lighthouse.scene.model import Object, Scene
    from lighthouse.scene.source import Source
    from lighthouse.scene.validate import check_scene

    objects = [Object(name="o0", parent="o2")] + [Object(name=f"o{i}", parent=f"o{i - 1}") for i in (1, 2)]
    with pytest.raises(SceneError, match="parents form a cycle: o0 -> o2 -> o1 -> o0"):
        check_scene(Scene(objects=objects), Source("s"))


def test_mesh_file_size_at_and_past_the_limit(tmp_path):
    sparse = tmp_path / "big.obj"  # sparse: no disk is used
    with open(sparse, "wb") as f:
        f.truncate(limits.MAX_MESH_FILE_BYTES)
    assert (
        limits.check_regular_file(sparse, "mesh file", limits.MAX_MESH_FILE_BYTES)
        == limits.MAX_MESH_FILE_BYTES
    )
    with open(sparse, "wb") as f:
        f.truncate(limits.MAX_MESH_FILE_BYTES + 1)
    with pytest.raises(SceneError, match="over the limit of 1073741824"):
        limits.check_regular_file(sparse, "mesh file", limits.MAX_MESH_FILE_BYTES)


def test_a_long_value_is_cut_in_its_message():
    with pytest.raises(SceneError) as info:
        scene_from_text('objects: [{mesh: sphere, scale: "' + "k" * 100_000 + '"}]')
    assert len(str(info.value)) < 300 and "… (100002 characters)" in str(info.value)  # its repr, quoted


def test_world_matrix_axis_at_and_past_the_limit():
    from lighthouse.scene import resolve

    at = limits.MIN_WORLD_AXIS * 1.001
    resolve(scene_from_text(f"objects: [{{mesh: sphere, name: a, scale: {at!r}}}]"))
    with pytest.raises(SceneError, match=r"objects\[1\]\.scale: .* through its parents is beyond float32"):
        resolve(
            scene_from_text(
                f"objects: [{{mesh: sphere, name: a, scale: {at!r}}}, {{mesh: sphere, parent: a, scale: 0.5}}]"
            )
        )


def test_the_memory_estimate_follows_the_frame():
    """A post-process outline's images and a geometry buffer count: 8192x8192 renders plainly
    (52 bytes a pixel, 3.25 GiB) and is refused with Canny's nine images (212, 13.2 GiB), before
    anything is allocated; 16384x16384 is refused plainly (13 GiB) naming the bytes a pixel."""
    big = "render: {size: [8192, 8192]}\n"
    scene_from_text(big + SPHERE)
    with pytest.raises(
        SceneError, match=r"needs about 13\.2 GiB of framebuffers and images \(212 bytes a pixel\)"
    ):
        scene_from_text(big + "outline: {method: canny}\n" + SPHERE)
    with pytest.raises(
        SceneError, match=r"render\.size: 16384x16384 .* about 13\.0 GiB .*\(52 bytes a pixel\)"
    ):
        scene_from_text("render: {size: [16384, 16384]}\n" + SPHERE)
    assert limits.render_bytes(100, 100, 1, 16, "sobel") == 100 * 100 * (20 + 16 + 48 + 32)


def test_8192_square_renders_within_its_budget(tmp_path):
    """The stated budget holds for the largest plain render it allows: peak RSS of a fresh process
    (measured 2.2 GB) under the estimate (3.25 GiB) and the 4 GiB limit."""
    import subprocess
    import sys

    scene = tmp_path / "big.yaml"
    scene.write_text("objects: [{mesh: icosphere, detail: 2}]\nrender: {size: [8192, 8192]}\n")
    code = (
        "import resource, sys; from lighthouse.cli import main\n"
        "try: main(['render', sys.argv[1], '-o', sys.argv[2]])\n"
        "except SystemExit as e: assert not e.code, e.code\n"
        "print(resource.getrusage(resource.RUSAGE_SELF).ru_maxrss * 1024)\n"
    )
    out = subprocess.run(
        [sys.executable, "-c", code, str(scene), str(tmp_path / "big.png")],
        capture_output=True,
        text=True,
        check=True,
    )
    peak = int(out.stdout.split()[-1])
    assert peak < limits.render_bytes(8192, 8192, 1) < limits.MAX_RENDER_BYTES, peak
    assert (tmp_path / "big.png").stat().st_size > 0
