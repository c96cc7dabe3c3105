"""Hostile input through compare (a cell is an error tile, the sheet is written) and a hypothesis
pass over YAML structure built from the model's own key names: never a traceback or an internal
error, only located one-line LighthouseErrors."""

from __future__ import annotations

import json
import os

import msgspec
import pytest
import yaml
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from lighthouse.errors import LighthouseError
from lighthouse.scene import model, resolve, scene_from_text
from tests.hostile.harness import baseline_seconds, lighthouse, within_bound
from tests.hostile.test_files import png_header


def _key_names() -> list[str]:
    names: set[str] = set()
    for value in vars(model).values():
        if isinstance(value, type) and issubclass(value, msgspec.Struct):
            names.update(value.__struct_fields__)
    return sorted(names)


KEYS = st.sampled_from(_key_names() + ["type", "point", "sphere", "x"])
SCALARS = st.one_of(
    st.none(),
    st.booleans(),
    st.integers(-(2**70), 2**70),
    st.floats(allow_nan=True),
    st.text(max_size=8),
    st.sampled_from(["sphere", "phong", "cel", "point", "auto", "1e400", "-0"]),
)
TREES = st.recursive(
    SCALARS,
    lambda inner: st.lists(inner, max_size=4) | st.dictionaries(KEYS, inner, max_size=5),
    max_leaves=30,
)


@settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.dictionaries(KEYS, TREES, max_size=6))
def test_random_yaml_structure_fails_only_as_one_located_line(data):
    text = yaml.safe_dump(data, allow_unicode=True)
    try:
        resolve(scene_from_text(text, "fuzz.yaml"))
    except LighthouseError as exc:
        assert "\n" not in str(exc) and str(exc).startswith("fuzz.yaml"), str(exc)


def test_a_cell_with_a_bomb_albedo_map_is_an_error_tile(tmp_path):
    png_header(tmp_path / "bomb.png", 16384, 16384)
    (tmp_path / "s.yaml").write_text("render: {size: [16, 16]}\nobjects: [{mesh: plane}]\n")
    run = lighthouse(
        "compare",
        "s.yaml",
        "--vary",
        "objects[0].material.albedo_map=null,bomb.png",
        "-o",
        "sheet.png",
        "--json",
        cwd=tmp_path,
    )
    assert run.code == 1 and (tmp_path / "sheet.png").is_file(), run.err
    cells = json.loads((tmp_path / "sheet.json").read_text())["cells"]
    assert cells[0]["failed"] is None and "over the limit of" in cells[1]["failed"]
    assert cells[1]["exit_code"] == 2
    assert len(run.errors()) == 1 and run.errors()[0].startswith("error: cell "), run.err


def test_compare_of_image_files_shows_an_unreadable_one_as_a_tile(tmp_path):
    from PIL import Image

    Image.new("RGB", (8, 8)).save(tmp_path / "a.png")
    png_header(tmp_path / "b.png", 16384, 16384)
    run = lighthouse("compare", "a.png", "b.png", "-o", "sheet.png", cwd=tmp_path)
    assert run.code == 1 and (tmp_path / "sheet.png").is_file(), run.err
    assert len(run.errors()) == 1 and "b.png" in run.errors()[0] and "over the limit" in run.errors()[0]


CELL_CASES = {
    # (the scene, the --vary, words of the failed cell's message)
    "singular world matrix": (
        "objects: [{mesh: sphere, name: a, scale: 1e-12}, {mesh: sphere, parent: a}]\n",
        "objects[1].scale=1,1e-12",
        "world matrix through its parents is beyond float32",
    ),
    "mesh beyond float32": (
        "objects: [{mesh: sphere}]\n",
        "objects[0].mesh=sphere,far.obj",
        "beyond float32",
    ),
    "symlink loop": (
        "objects: [{mesh: sphere}]\n",
        "objects[0].mesh=sphere,loop_a.obj",
        "mesh file not found",
    ),
}


@pytest.mark.parametrize("case", list(CELL_CASES), ids=list(CELL_CASES))
def test_a_hostile_cell_is_an_error_tile_and_the_sheet_completes(case, tmp_path):
    scene, vary, words = CELL_CASES[case]
    (tmp_path / "far.obj").write_text("v 0 0 0\nv 1e39 0 0\nv 0 1 0\nf 1 2 3\n")
    os.symlink("loop_b.obj", tmp_path / "loop_a.obj")
    os.symlink("loop_a.obj", tmp_path / "loop_b.obj")
    (tmp_path / "s.yaml").write_text("render: {size: [16, 16]}\n" + scene)
    run = lighthouse("compare", "s.yaml", "--vary", vary, "-o", "sheet.png", "--json", cwd=tmp_path)
    assert run.code == 1 and (tmp_path / "sheet.png").is_file(), run.err
    cells = json.loads((tmp_path / "sheet.json").read_text())["cells"]
    assert cells[0]["failed"] is None and words in cells[1]["failed"], cells
    assert len(run.errors()) == 1 and run.errors()[0].startswith("error: cell "), run.err
    assert within_bound(run, tmp_path), (run.seconds, baseline_seconds(tmp_path))


@settings(max_examples=25, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(st.dictionaries(KEYS, TREES, max_size=4))
def test_random_yaml_structure_through_the_cli(tmp_path, capsys, data):
    from lighthouse.cli import main

    scene = tmp_path / "fuzz.yaml"
    scene.write_text(yaml.safe_dump({"render": {"size": [8, 8]}, **data}, allow_unicode=True))
    try:
        main(["render", str(scene), "-o", str(tmp_path / "out.png")])
    except SystemExit as exc:
        code = exc.code
    err = capsys.readouterr().err
    assert code in (0, 1, 2) and "internal error" not in err and "Traceback" not in err, err
    assert len([line for line in err.splitlines() if line.startswith("error:")]) <= 1, err
