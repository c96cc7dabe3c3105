"""Where render, watch and compare write (lighthouse.output.targets): no two scenes of a batch on
one file, suffixes that name the format or are refused, and no target that a rename cannot
replace. Each case: the exit status, the one error line, and what is on disk."""

from __future__ import annotations

import os
import shutil
import typing
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from lighthouse.output.formats import FORMATS, NAMES
from tests.helpers import run_cli

ROOT = Path(__file__).parents[2]
MINIMAL = ROOT / "scenes" / "minimal.yaml"
SMALL = ("--size", "16x8")


def cli(capsys, *args: str) -> tuple[int, str, list[str]]:
    """``lighthouse ARGS`` in this process: status, stdout and the lines on stderr."""
    code = run_cli(*args)
    captured = capsys.readouterr()
    return code, captured.out, captured.err.splitlines()


def tree(folder: Path) -> list[str]:
    """Every file and folder under ``folder``, hidden ones (a temporary file) included."""
    return sorted(str(p.relative_to(folder)) for p in folder.rglob("*"))


def png_size(path: Path) -> tuple[int, int]:
    with Image.open(path) as im:
        assert im.format == "PNG"
        im.load()  # the whole file decodes
        return im.size


@pytest.fixture
def here(tmp_path, monkeypatch) -> Path:
    """tmp_path as the current folder, with the minimal scene as x.yaml."""
    monkeypatch.chdir(tmp_path)
    shutil.copy(MINIMAL, tmp_path / "x.yaml")
    return tmp_path


# --- collisions -------------------------------------------------------------------------------


def test_scenes_of_one_stem_in_two_folders_are_refused_before_anything_renders(here, capsys):
    for sub in ("a", "b"):
        (here / sub).mkdir()
        shutil.copy(MINIMAL, here / sub / "x.yaml")
    code, out, err = cli(capsys, "render", "a/x.yaml", "b/x.yaml", "-o", "out/", *SMALL)
    assert code == 2 and out == ""
    assert err == [
        "error: a/x.yaml and b/x.yaml would both write out/x.png: nothing was rendered "
        "(rename one, or render them to separate folders)"
    ]
    assert not (here / "out").exists()


def test_one_scene_given_twice_is_a_collision_too(here, capsys):
    code, out, err = cli(capsys, "render", "x.yaml", "x.yaml", "--format", "exr", *SMALL)
    assert code == 2 and out == ""
    assert err == [
        "error: x.yaml and x.yaml would both write x.exr: nothing was rendered "
        "(rename one, or render them to separate folders)"
    ]
    assert tree(here) == ["x.yaml"]


def test_the_collision_follows_each_scenes_own_format(here, capsys):
    """A stem shared by a png scene and an exr scene writes two files: the final paths differ."""
    for sub, fmt in (("a", "png"), ("b", "exr")):
        (here / sub).mkdir()
        (here / sub / "x.yaml").write_text(MINIMAL.read_text() + f"\nrender: {{format: {fmt}}}\n")
    code, out, err = cli(capsys, "render", "a/x.yaml", "b/x.yaml", "-o", "out", *SMALL)
    assert (code, err) == (0, [])
    assert out.split() == ["out/x.png", "out/x.exr"] and tree(here / "out") == ["x.exr", "x.png"]
    # Made exr by --set, both would write out/x.exr.
    code, out, err = cli(
        capsys, "render", "a/x.yaml", "b/x.yaml", "-o", "out2", "--set", "render.format=exr", *SMALL
    )
    assert code == 2 and out == "" and len(err) == 1
    assert err[0].startswith("error: a/x.yaml and b/x.yaml would both write out2/x.exr: ")
    assert not (here / "out2").exists()


def test_a_scene_of_a_shared_stem_that_does_not_load_is_reported_in_its_turn(here, capsys):
    """Only scenes of a shared stem are loaded before rendering (for their format); one that fails
    to load collides with nothing and is reported as any failing scene is."""
    for sub in ("a", "b"):
        (here / sub).mkdir()
    shutil.copy(MINIMAL, here / "a" / "x.yaml")
    (here / "b" / "x.yaml").write_text("objects: [{mesh: sphere}]\nshading: {model: phongg}\n")
    code, out, err = cli(capsys, "render", "a/x.yaml", "b/x.yaml", "-o", "out", *SMALL)
    assert (code, out) == (2, "out/x.png\n")
    assert len(err) == 1 and err[0].startswith("error: b/x.yaml:2:18: shading.model")
    assert tree(here / "out") == ["x.png"]


def test_a_scene_named_like_an_image_keeps_its_whole_stem_in_a_folder(here, capsys):
    """The issue's case: x.yaml and x.png.yaml both wrote out/x.png. In a folder each image is
    <scene stem>.<format>, the suffix always added, so they are two files."""
    shutil.copy(MINIMAL, here / "x.png.yaml")
    code, out, err = cli(capsys, "render", "x.yaml", "x.png.yaml", "-o", "out/", *SMALL)
    assert (code, err) == (0, [])
    assert out.split() == ["out/x.png", "out/x.png.png"]
    assert tree(here / "out") == ["x.png", "x.png.png"]
    assert all(png_size(here / "out" / n) == (16, 8) for n in ("x.png", "x.png.png"))


# --- suffixes ---------------------------------------------------------------------------------


@pytest.mark.parametrize("name", ["out.jpg", "out.png.bak", "render.v2"])
def test_a_suffix_that_names_no_format_is_an_error(here, capsys, name):
    code, out, err = cli(capsys, "render", "x.yaml", "-o", name, *SMALL)
    suffix = Path(name).suffix
    assert (code, out) == (2, "")
    assert err == [f"error: -o {name}: {suffix} is not an output format (png, exr)"]
    assert tree(here) == ["x.yaml"]


def test_a_suffix_that_names_a_format_is_the_format(here, capsys):
    assert cli(capsys, "render", "x.yaml", "-o", "a.EXR", *SMALL)[:2] == (0, "a.EXR\n")
    assert cli(capsys, "render", "x.yaml", "-o", "b.png", *SMALL)[:2] == (0, "b.png\n")
    assert (here / "a.EXR").read_bytes()[:4] == b"\x76\x2f\x31\x01"  # the OpenEXR magic number
    assert png_size(here / "b.png") == (16, 8)
    code, out, err = cli(capsys, "render", "x.yaml", "-o", "c.png", "--format", "exr", *SMALL)
    assert (code, out, err) == (2, "", ["error: -o c.png: the suffix .png contradicts --format exr"])
    assert tree(here) == ["a.EXR", "b.png", "x.yaml"]


def test_a_name_without_suffix_gets_the_formats(here, capsys):
    assert cli(capsys, "render", "x.yaml", "-o", "plain", *SMALL) == (0, "plain.png\n", [])
    assert cli(capsys, "render", "x.yaml", "-o", "plain", "--format", "exr", *SMALL) == (0, "plain.exr\n", [])
    assert tree(here) == ["plain.exr", "plain.png", "x.yaml"]


# --- targets a rename cannot replace ----------------------------------------------------------


def test_dev_null_is_refused_and_nothing_is_written_beside_it(here, capsys):
    code, out, err = cli(capsys, "render", "x.yaml", "-o", os.devnull, *SMALL)
    assert (code, out) == (2, "")
    assert err == [
        f"error: -o {os.devnull}: a character device, not a regular file: an image is written to a new "
        "file and renamed over its target (give a file name)"
    ]
    assert not Path(f"{os.devnull}.png").exists()


def test_a_named_pipe_is_refused_before_rendering(here, capsys):
    os.mkfifo(here / "pipe.png")
    code, out, err = cli(capsys, "render", "x.yaml", "-o", "pipe.png", *SMALL)
    assert (code, out) == (2, "") and len(err) == 1
    assert err[0].startswith("error: -o pipe.png: a named pipe, not a regular file: ")
    assert tree(here) == ["pipe.png", "x.yaml"]


def test_a_folder_where_the_image_would_go_is_one_error_line(here, capsys):
    (here / "out.png").mkdir()
    code, out, err = cli(capsys, "render", "x.yaml", "-o", "out", *SMALL)
    assert (code, out) == (2, "") and len(err) == 1
    assert err[0].startswith("error: out.png: a folder, not a regular file: ")
    assert tree(here) == ["out.png", "x.yaml"]


def test_in_a_batch_a_target_that_cannot_be_replaced_fails_that_scene_only(here, capsys):
    shutil.copy(MINIMAL, here / "y.yaml")
    (here / "out" / "x.png").mkdir(parents=True)
    code, out, err = cli(capsys, "render", "x.yaml", "y.yaml", "-o", "out", "--format", "png", *SMALL)
    assert (code, out) == (2, "out/y.png\n") and len(err) == 1
    assert err[0].startswith("error: out/x.png: a folder, not a regular file: ")
    assert tree(here / "out") == ["x.png", "y.png"] and png_size(here / "out" / "y.png") == (16, 8)


# --- watch and compare follow the same rules ---------------------------------------------------


@pytest.mark.parametrize(
    ("target", "message"),
    [
        ("out.jpg", "-o out.jpg: .jpg is not an output format (png, exr)"),
        (os.devnull, f"-o {os.devnull}: a character device, not a regular file: "),
    ],
)
def test_watch_refuses_the_same_targets_before_its_first_render(here, capsys, target, message):
    code, out, err = cli(capsys, "watch", "x.yaml", "-o", target)
    assert (code, out) == (2, "") and len(err) == 1 and err[0].startswith(f"error: {message}")
    assert tree(here) == ["x.yaml"]


def test_compare_refuses_a_json_name_for_its_sheet(here, capsys):
    """``-o s.json --json`` wrote s.json.png and s.json.json."""
    code, out, err = cli(
        capsys, "compare", "x.yaml", "--vary", "shading.model=lambert", "-o", "s.json", "--json"
    )
    assert (code, out, err) == (2, "", ["error: -o s.json: .json is not an output format (png, exr)"])
    code, out, err = cli(capsys, "compare", "x.yaml", "--vary", "shading.model=lambert", "-o", os.devnull)
    assert (code, out) == (2, "") and err[0].startswith(f"error: -o {os.devnull}: a character device")
    assert tree(here) == ["x.yaml"]


def test_compare_writes_its_table_beside_the_sheet_with_the_sheets_stem(here, capsys):
    args = ("compare", "x.yaml", "--vary", "shading.model=lambert,phong", *SMALL, "--json")
    assert cli(capsys, *args, "-o", "s") == (0, "s.png\ns.json\n", [])
    assert cli(capsys, *args, "-o", "t.exr") == (0, "t.exr\nt.json\n", [])
    assert tree(here) == ["s.json", "s.png", "t.exr", "t.json", "x.yaml"]
    # A table that could not be written is an error before the cells render.
    (here / "u.json").mkdir()
    code, out, err = cli(capsys, *args, "-o", "u.png")
    assert (code, out) == (2, "") and len(err) == 1 and err[0].startswith("error: u.json: a folder, not")
    assert not (here / "u.png").exists()


# --- one table of formats ------------------------------------------------------------------------


def test_every_list_of_formats_is_the_table():
    import click

    from lighthouse.cli import compare, render
    from lighthouse.scene.convert import CHOICES
    from lighthouse.scene.model import Render

    assert NAMES == ("png", "exr") and all(f.suffix == f".{f.name}" for f in FORMATS.values())
    assert typing.get_args(typing.get_type_hints(Render, include_extras=True)["format"].__origin__) == NAMES
    assert CHOICES["format"] == NAMES
    for command in (render.command, compare.command):
        (fmt,) = [p for p in command.params if p.name == "fmt"]
        assert isinstance(fmt.type, click.Choice) and tuple(fmt.type.choices) == NAMES


def test_the_renders_are_the_same_image_whatever_the_target(here, capsys):
    """A refused or renamed target changes where the image goes, never what it is."""
    assert cli(capsys, "render", "x.yaml", "-o", "one.png", *SMALL)[0] == 0
    assert cli(capsys, "render", "x.yaml", "-o", "folder/", *SMALL)[0] == 0
    a, b = (np.asarray(Image.open(here / p)) for p in ("one.png", "folder/x.png"))
    np.testing.assert_array_equal(a, b)
