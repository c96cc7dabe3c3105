"""Comparison sheets: geometry for 1, 2 and 3 varied keys, labels that can be found, the reference
column's error figures, difference panels, file mode, and failures."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
from PIL import Image, ImageDraw

from lighthouse.cli.app import App
from lighthouse.cli.compare import scene_sheet
from lighthouse.exact.scene import reference_image
from lighthouse.jobs.comparison import file_sheet
from lighthouse.output.encode import to_8bit
from lighthouse.output.heatmap import colormap
from lighthouse.output.sheet import BG, FG, SIZES, draw, font, layout
from lighthouse.scene import load_scene, resolve
from tests.helpers import run_cli

ROOT = Path(__file__).parents[2]
SPHERE = ROOT / "scenes" / "reference_sphere.yaml"
SMALL = ["render.size=[64, 48]", "objects[0].detail=12"]


def build(varies, reference=None, diff=False, baseline=None, floats=False):
    return scene_sheet(App(), SPHERE, varies, list(SMALL), None, reference, diff, baseline, floats)


def test_one_key_is_a_row(session):
    sheet, _ = build(["shading.model=lambert,phong,blinn-phong"])
    lay = layout(sheet)
    cells = sorted(lay.images.items())
    assert [k for k, _ in cells] == [(0, 0, 0), (0, 0, 1), (0, 0, 2)]
    ys = {xy[1] for _, xy in cells}
    xs = [xy[0] for _, xy in cells]
    assert len(ys) == 1 and np.all(np.diff(xs) == 64 + 8)  # one row, cells a gap apart
    pixels = draw(sheet, lay)
    floats, _ = build(["shading.model=lambert,phong,blinn-phong"], floats=True)  # as an EXR sheet keeps them
    for (g, r, c), (x, y) in cells:  # every cell is painted where the layout says, unchanged
        reduced = sheet.grids[g].cells[r][c].image  # reduced as soon as rendered: the 8-bit tile
        assert reduced.dtype == np.uint8
        np.testing.assert_array_equal(reduced, to_8bit(floats.grids[g].cells[r][c].image))
        np.testing.assert_array_equal(pixels[y : y + 48, x : x + 64], reduced)


def test_two_keys_are_a_grid_first_down_second_across(session):
    sheet, table = build(["shading.model=lambert,phong", "shading.precision=face,vertex,fragment"])
    lay = layout(sheet)
    assert sorted(lay.images) == [(0, r, c) for r in range(2) for c in range(3)]
    assert lay.images[(0, 0, 1)][1] == lay.images[(0, 0, 0)][1] < lay.images[(0, 1, 0)][1]
    assert lay.images[(0, 1, 0)][0] == lay.images[(0, 0, 0)][0]
    headers = [t for k, t, _ in lay.texts if k == "header"]
    assert "shading.model=phong" in headers and any(h.startswith("shading.precision=") for h in headers)
    assert [c["settings"] for c in table["cells"]][:2] == [
        {"shading.model": "lambert", "shading.precision": "face"},
        {"shading.model": "lambert", "shading.precision": "vertex"},
    ]
    w, h = lay.size
    for x, y in lay.images.values():  # inside the sheet, within its padding
        assert x >= 16 and x + 64 <= w - 16 and y >= 16 and y + 48 <= h - 16


def test_three_keys_stack_one_grid_per_value_of_the_third(session):
    sheet, _ = build(
        ["shading.model=lambert,phong", "shading.precision=vertex,fragment", "objects[0].detail=8,16"]
    )
    lay = layout(sheet)
    assert sorted({g for g, _, _ in lay.images}) == [0, 1]
    headings = [t for k, t, _ in lay.texts if k == "heading"]
    assert headings == ["objects[0].detail=8", "objects[0].detail=16"]
    bottom_of_first = max(y for (g, _, _), (_, y) in lay.images.items() if g == 0)
    top_of_second = min(y for (g, _, _), (_, y) in lay.images.items() if g == 1)
    assert top_of_second > bottom_of_first + 48


def test_a_label_can_be_found_where_the_layout_put_it(session):
    sheet, _ = build(["shading.model=lambert,phong"])
    lay = layout(sheet)
    pixels = draw(sheet, lay)
    kind, text, (x, y) = next(t for t in lay.texts if t[1] == "phong")  # "model=" wraps before it
    # Draw the same label alone, with the same font, and find it at that place in the sheet.
    f = font(SIZES[kind])
    x1, y1 = f.getbbox(text)[2:]
    stamp = Image.new("RGB", (x1, y1), BG)
    ImageDraw.Draw(stamp).text((0, 0), text, fill=FG, font=f)
    np.testing.assert_array_equal(pixels[y : y + y1, x : x + x1], np.asarray(stamp))
    dark = np.asarray(stamp).mean(-1) < 128
    assert dark.sum() > 30  # there is text in it, dark on the light sheet background


def test_reference_column_and_error_figures_match_the_reference_module(session):
    sheet, table = build(["shading.precision=vertex,fragment"], reference="analytic", floats=True)
    assert sheet.grids[0].col_headers[-1] == "exact reference"
    for cell, row in zip(sheet.grids[0].cells[0][:2], table["cells"], strict=True):
        scene = resolve(
            load_scene(SPHERE, [*SMALL, f"shading.precision={row['settings']['shading.precision']}"])
        )
        ref = reference_image(scene)
        np.testing.assert_array_equal(
            sheet.grids[0].cells[0][2].image,
            reference_image(resolve(load_scene(SPHERE, [*SMALL, "shading.precision=vertex"]))).rgba,
        )
        from scipy.ndimage import binary_erosion

        # Coverage from a transparent-background render of the same settings.
        clear = session.render(
            resolve(
                load_scene(
                    SPHERE,
                    [
                        *SMALL,
                        "render.background=[0, 0, 0, 0]",
                        f"shading.precision={row['settings']['shading.precision']}",
                    ],
                )
            )
        )
        both = binary_erosion((clear[..., 3] > 0) & ref.mask)
        err = np.abs(cell.image[..., :3][both] - ref.rgba[..., :3][both]) * 255
        assert row["error"]["rmse_steps"] == pytest.approx(np.sqrt((err**2).mean()), rel=1e-6)
        assert row["error"]["max_steps"] == pytest.approx(err.max(), rel=1e-6)
        assert row["render_s"] > 0


def test_difference_panels_are_zero_for_identical_inputs(tmp_path):
    a = tmp_path / "a.png"
    assert run_cli("render", str(SPHERE), "-o", str(a), "--size", "48x48") == 0
    sheet, table = file_sheet([a, a], diff=True, baseline=None)
    for cell in sheet.grids[0].cells[0]:
        assert cell.diff is not None and cell.diff.max() == 0
    assert table["cells"][1]["error"]["rmse_steps"] == 0
    lay = layout(sheet)
    x, y = lay.diffs[(0, 0, 1)]
    np.testing.assert_array_equal(
        draw(sheet, lay)[y : y + 48, x : x + 48], np.broadcast_to(colormap(np.zeros(1)), (48, 48, 3))
    )


def test_file_mode_shows_exr_like_png_and_rejects_mismatched_sizes(tmp_path, capsys):
    png, exr, small = tmp_path / "a.png", tmp_path / "a.exr", tmp_path / "small.png"
    for out, size in ((png, "48x48"), (exr, "48x48"), (small, "32x32")):
        assert run_cli("render", str(SPHERE), "-o", str(out), "--size", size) == 0
    sheet, _ = file_sheet([png, exr], diff=True, baseline=None)
    from lighthouse.output.images import read_exr

    unclipped = read_exr(exr)[..., :3].max(-1) <= 1.0  # above 1, the PNG clips what the EXR keeps
    # Half an sRGB step is up to 1.2 linear steps near white: the PNG's rounding, nothing more.
    assert sheet.grids[0].cells[0][1].diff[unclipped].max() < 1.25
    capsys.readouterr()
    assert run_cli("compare", str(png), str(small), "-o", str(tmp_path / "s.png")) == 2
    err = capsys.readouterr().err
    assert "small.png: 32x32, but" in err and "must be the same size" in err
    assert not (tmp_path / "s.png").exists()


def test_bad_vary_fails_before_any_cell_renders(tmp_path, capsys):
    out = tmp_path / "sheet.png"
    assert run_cli("compare", str(SPHERE), "--vary", "shading.model=phong,phongg", "-o", str(out)) == 2
    err = capsys.readouterr().err.strip()
    assert err.startswith("error: --vary shading.model: shading.model: 'phongg' is not one of")
    assert not out.exists()
    assert run_cli("compare", str(SPHERE), "--vary", "shading.modle=phong", "-o", str(out)) == 2
    assert "unknown key 'modle' (did you mean 'model'?)" in capsys.readouterr().err


def test_a_failing_cell_becomes_an_error_tile_and_the_sheet_completes(tmp_path, capsys):
    out = tmp_path / "sheet.png"
    code = run_cli(
        "compare", str(SPHERE), "--vary", "render.size=[48, 48],[40000, 48]", "-o", str(out), "--json"
    )
    assert code == 1 and out.exists()
    table = json.loads(out.with_suffix(".json").read_text())
    assert (
        table["cells"][0]["failed"] is None and "exceeds this context's limit" in table["cells"][1]["failed"]
    )
    assert "error: cell render.size=[40000, 48]" in capsys.readouterr().err


def test_exr_sheet_holds_the_raw_linear_cells(tmp_path):
    out = tmp_path / "sheet.exr"
    assert (
        run_cli(
            "compare", str(SPHERE), "--vary", "shading.model=phong,lambert", "--size", "40x40", "-o", str(out)
        )
        == 0
    )
    from lighthouse.output.images import read_exr

    grid = read_exr(out)
    assert grid[..., :3].max() > 1.0  # linear values above 1 survive (a PNG sheet would clip them)


def test_check_spaces_passes_for_rigid_scenes_and_explains_non_uniform_scale(capsys):
    assert (
        run_cli("check", "--spaces", str(ROOT / "scenes" / "world.yaml"), "--set", "render.size=[96, 72]")
        == 0
    )
    assert "agree within 8-bit quantisation" in capsys.readouterr().out
    code = run_cli(
        "check",
        "--spaces",
        str(ROOT / "scenes" / "world.yaml"),
        "--set",
        "render.size=[96, 72]",
        "--set",
        "objects.banzai.scale=[1, 1.6, 0.8]",
    )
    err = capsys.readouterr().err
    assert code == 1 and "non-uniform scale of banzai, head" in err


def test_baseline_cell_diffs_are_against_that_cell_of_the_same_row(session):
    sheet, _ = build(
        ["shading.model=lambert,phong", "shading.precision=vertex,fragment"],
        diff=True,
        baseline="shading.precision=fragment",
    )
    for row in sheet.grids[0].cells:
        vertex, fragment = row
        assert fragment.diff.max() == 0  # the baseline against itself
        assert vertex.diff.max() > 1  # Gouraud differs from per fragment by more than a step
    assert sheet.diff_scale is not None and sheet.diff_scale >= max(
        r[0].diff.max() for r in sheet.grids[0].cells
    )


def test_a_baseline_that_is_not_varied_is_refused(capsys, tmp_path):
    code = run_cli(
        "compare",
        str(SPHERE),
        "--vary",
        "shading.model=lambert,phong",
        "--diff",
        "--baseline",
        "shading.precision=fragment",
        "-o",
        str(tmp_path / "never.png"),  # refused before anything is written
    )
    assert code == 2
    assert (
        "--baseline shading.precision=fragment: shading.precision is not a varied key"
        in capsys.readouterr().err
    )


# --- Keys a cell cannot use: left out of that cell, and the footer says so ------------------------


def footer_lines(sheet) -> list[str]:
    return [t for k, t, _ in layout(sheet).texts if k == "footer"]


def plain_render_refuses(tmp_path, *sets: str) -> bool:
    """A plain render of the sphere with these settings exits 2, before anything is written."""
    args = [a for kv in sets for a in ("--set", kv)]
    code = run_cli("render", str(SPHERE), *args, "-o", str(tmp_path / "never.png"))
    return code == 2 and not (tmp_path / "never.png").exists()


def test_a_key_the_cells_model_does_not_read_is_left_out_of_that_cell_only(session, capsys, tmp_path):
    sets = [*SMALL, "shading.cel_specular=0.9"]
    sheet, table = scene_sheet(
        App(), SPHERE, ["shading.model=cel,gooch"], sets, None, None, False, None, True
    )
    cel, gooch = sheet.grids[0].cells[0]
    # Each cell is the plain render of what it kept: the cel cell with its band, gooch without it.
    with_band = session.render(resolve(load_scene(SPHERE, [*sets, "shading.model=cel"])))
    np.testing.assert_array_equal(cel.image, with_band)
    plain = session.render(resolve(load_scene(SPHERE, [*SMALL, "shading.model=gooch"])))
    np.testing.assert_array_equal(gooch.image, plain)
    assert "cel_specular: not used by gooch (left out of 1 cell)" in footer_lines(sheet)
    assert [c["left_out"] for c in table["cells"]] == [
        [],
        [{"key": "cel_specular", "reason": "not used by gooch"}],
    ]
    assert table["notes"] == ["cel_specular: not used by gooch (left out of 1 cell)"]
    # A plain render of the gooch cell's settings still refuses the key.
    assert plain_render_refuses(tmp_path, "shading.model=gooch", "shading.cel_specular=0.9")
    assert "shading.cel_specular: applies to cel and cel-gooch shading, not gooch" in capsys.readouterr().err


def test_left_out_keys_of_one_reason_share_a_footer_line(tmp_path):
    scene = tmp_path / "toon.yaml"
    scene.write_text(
        "objects: [{mesh: sphere, detail: 12}]\n"
        "shading: {model: cel, ramp: {steps: 3}, cel_specular: 0.8}\nrender: {size: [32, 32]}\n"
    )
    sheet, table = scene_sheet(
        App(), scene, ["shading.model=cel,gooch,cel-gooch,blinn-phong"], [], None, None, False, None
    )
    note = "ramp and cel_specular: not used by gooch and blinn-phong (left out of 2 cells)"
    assert table["notes"] == [note]
    assert note in " ".join(footer_lines(sheet))  # wrapped to the narrow sheet's width


def test_an_object_whose_model_reads_the_scenes_key_keeps_it_in_a_cell_that_leaves_it_out(tmp_path):
    from lighthouse.scene.vary import load_cell

    scene = tmp_path / "two.yaml"
    scene.write_text(
        "objects: [{name: a, mesh: sphere, shading: {model: cel}}, {name: b, mesh: sphere}]\n"
        "shading: {model: cel, cel_specular: 0.7}\n"
    )
    file, left = load_cell(scene, [("--vary", "shading.model=gooch")])
    a, b = file.scene.objects
    assert (a.shading.model, a.shading.cel_specular) == ("cel", 0.7)  # as it would have inherited it
    assert (b.shading.model, b.shading.cel_specular) == ("gooch", None)
    assert [(o.key, o.by) for o in left] == [("cel_specular", "gooch")]
    # An object's own key its own model does not read is left out of it too.
    file, left = load_cell(
        scene, [("--vary", "objects.a.shading.model=phong"), "objects.a.shading.ramp.steps=2"]
    )
    assert [(o.key, o.by) for o in left] == [("ramp", "phong")]
    assert file.scene.objects[1].shading.cel_specular == 0.7  # b (cel) keeps the scene's


def test_a_post_outline_cell_renders_single_sample_and_the_footer_says_so(session, capsys, tmp_path):
    sets = [*SMALL, "render.samples=4"]
    sheet, table = scene_sheet(
        App(), SPHERE, ["outline.method=hull,sobel"], sets, None, None, False, None, True
    )
    hull, sobel = sheet.grids[0].cells[0]
    np.testing.assert_array_equal(
        hull.image, session.render(resolve(load_scene(SPHERE, [*sets, "outline.method=hull"])))
    )
    np.testing.assert_array_equal(
        sobel.image, session.render(resolve(load_scene(SPHERE, [*SMALL, "outline.method=sobel"])))
    )
    assert "samples: sobel outlines work on single-sample buffers (left out of 1 cell)" in footer_lines(sheet)
    assert table["cells"][0]["left_out"] == []
    assert plain_render_refuses(tmp_path, "render.samples=4", "outline.method=sobel")
    assert "sobel outlines work on single-sample buffers: use samples: 1" in capsys.readouterr().err


def test_a_cells_warning_is_on_stderr_once_and_on_the_sheet_with_its_cell_count(capsys):
    sets = [*SMALL, "outline.method=hull"]
    varies = ["render.background=[0, 0, 0],[1, 1, 1]", "shading.model=lambert,phong"]
    sheet, table = scene_sheet(App(), SPHERE, varies, sets, None, None, False, None)
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith(
        "warning: --set outline.method: outline.color [0, 0, 0] equals"
    )
    assert table["notes"] == ["warning (2 cells): " + err[0].removeprefix("warning: ")]
    assert " ".join(footer_lines(sheet)).startswith(table["notes"][0])


def test_varying_a_key_that_no_cell_can_use_is_refused(capsys, tmp_path):
    code = run_cli(
        "compare",
        str(SPHERE),
        "--vary",
        "shading.cel_specular=0.5,0.9",
        "--set",
        "shading.model=gooch",
        "-o",
        str(tmp_path / "never.png"),  # refused before anything is written
    )
    assert code == 2
    err = capsys.readouterr().err.strip()
    assert err == "error: --vary shading.cel_specular: not used by gooch (in every cell)"


def test_cells_rendered_by_two_worker_processes_are_the_same(session):
    """compare --jobs 2: each worker process has its own context; the cells' images, references,
    differences and error figures are those of one process (their times aside)."""
    varies = ["shading.model=lambert,phong,blinn-phong", "shading.precision=face,fragment"]
    one, t1 = build(varies, reference="analytic", diff=True)
    two, t2 = scene_sheet(App(), SPHERE, varies, list(SMALL), None, "analytic", True, None, False, 2)
    for g1, g2 in zip(one.grids, two.grids, strict=True):
        for r1, r2 in zip(g1.cells, g2.cells, strict=True):
            for a, b in zip(r1, r2, strict=True):
                np.testing.assert_array_equal(a.image, b.image)
                assert (a.diff is None) == (b.diff is None)
                if a.diff is not None:
                    np.testing.assert_array_equal(a.diff, b.diff)
    strip = lambda t: [{k: v for k, v in c.items() if k != "render_s"} for c in t["cells"]]  # noqa: E731
    assert strip(t1) == strip(t2) and all(c["error"] for c in t2["cells"])


CUSTOM = ROOT / "tests" / "render" / "data" / "custom_blinn_phong.glsl"


@pytest.mark.parametrize("order", ["blinn-phong,custom", "custom,blinn-phong"])
def test_a_custom_model_cell_says_the_reference_cannot_know_it(tmp_path, order):
    """--reference analytic beside a custom model: the built-in cell has its error, the custom cell
    a note instead (and no failure); with the custom cell first, the reference column says why it
    is empty. The custom Blinn-Phong is the built-in one's image within a step."""
    out = tmp_path / "sheet.png"
    args = ["compare", str(SPHERE), "--vary", f"shading.model={order}", "--reference", "analytic"]
    args += ["--set", f"shading.glsl={CUSTOM}", "--size", "64x48", "--json", "-o", str(out)]
    assert run_cli(*args) == 0
    cells = {
        c["settings"]["shading.model"]: c for c in json.loads(out.with_suffix(".json").read_text())["cells"]
    }
    assert cells["custom"]["failed"] is None and cells["custom"]["error"] is None
    assert cells["custom"]["no_reference"] == "no exact reference: custom shading is your own GLSL (sphere)"
    assert cells["blinn-phong"]["no_reference"] is None and cells["blinn-phong"]["error"]["rmse_steps"] < 0.5
    sets = [*SMALL, f"shading.glsl={CUSTOM}"]
    sheet, _ = scene_sheet(
        App(), SPHERE, [f"shading.model={order}"], sets, None, "analytic", False, None, True
    )
    tiles = {c.label.split("=")[1]: c for c in sheet.grids[0].cells[0][:2]}
    assert "no exact reference" in " ".join(tiles["custom"].notes)
    assert np.abs(tiles["custom"].image - tiles["blinn-phong"].image).max() <= 1 / 255
    ref_tile = sheet.grids[0].cells[0][2]
    assert (ref_tile.image is None) == order.startswith("custom")


def test_uniforms_are_left_out_of_a_cell_with_no_glsl_to_read_them(tmp_path):
    out = tmp_path / "sheet.png"
    scene = ROOT / "scenes" / "custom_wrap.yaml"
    args = ["compare", str(scene), "--vary", "shading.model=blinn-phong,custom", "--size", "48x48", "--json"]
    assert run_cli(*args, "-o", str(out)) == 0
    table = json.loads(out.with_suffix(".json").read_text())
    assert table["notes"] == ["glsl and uniforms: not used by blinn-phong (left out of 1 cell)"]
    assert [c["failed"] for c in table["cells"]] == [None, None]


def test_a_sheets_layout_does_not_depend_on_how_long_its_cells_took():
    """The time under a narrow cell is one word: 9.8 ms and 123.4 ms take the same lines (a merged
    sheet once came out 17 pixels shorter than the same comparison rendered whole)."""
    import numpy as np

    from lighthouse.jobs.comparison import time_note
    from lighthouse.output.sheet import Cell, Grid, Sheet

    def sheet(seconds: float) -> Sheet:
        cell = Cell(
            np.zeros((40, 40, 4), np.float32), "model=phong", ("rmse 0.12 max 3 steps", time_note(seconds))
        )
        return Sheet("t", [Grid(None, ["a"], ["b"], [[cell]])], "footer")

    fast, slow = layout(sheet(0.0098)), layout(sheet(0.1234))
    assert fast.size == slow.size
    assert [t[1] for t in slow.texts if t[0] == "note"] == ["rmse", "0.12", "max 3", "steps", "123.4\u00a0ms"]
