"""One rule for a key an override makes inapplicable (issue #25): left out with one warning naming
the override, in render, the API and compare alike (compare's cells did, render refused:
`render --set shading.model=blinn-phong` failed on every cel scene); a key the file itself holds
where nothing reads it stays the file's error."""

from __future__ import annotations

import warnings
from pathlib import Path

import pytest

import lighthouse
from lighthouse.cli import main
from lighthouse.errors import SceneError, SceneWarning
from lighthouse.scene import load_scene

TOON = Path(__file__).parents[2] / "scenes" / "toon_sphere.yaml"  # cel: a ramp and a cel_specular
NOTES = [
    "--set shading.model=blinn-phong: shading.ramp left out: not used by blinn-phong",
    "--set shading.model=blinn-phong: shading.cel_specular left out: not used by blinn-phong",
]


def test_render_leaves_them_out_with_a_warning_each(tmp_path, capsys):
    with pytest.raises(SystemExit) as info:
        main(["render", str(TOON), "--set", "shading.model=blinn-phong", "-o", str(tmp_path / "t.png")])
    err = capsys.readouterr().err.splitlines()
    assert info.value.code == 0 and err == [f"warning: {n}" for n in NOTES]


def test_the_scene_is_the_file_without_them():
    file = load_scene(TOON, ["shading.model=blinn-phong", "render.size=[16, 16]"])  # the size is not named
    assert file.notes == tuple(NOTES)
    assert file.scene.shading.ramp.steps is None and file.scene.shading.cel_specular is None


def test_the_api_warns_as_python_warns():
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        lighthouse.render(TOON, set={"shading.model": "blinn-phong"}, size=(16, 16))
    said = [str(w.message) for w in caught if issubclass(w.category, SceneWarning)]
    assert said == [n.replace("=blinn-phong", '="blinn-phong"') for n in NOTES]
    assert caught[0].filename == __file__  # at the caller's line


def test_a_files_own_inapplicable_key_is_still_its_error(tmp_path):
    path = tmp_path / "own.yaml"
    path.write_text("objects: [{mesh: sphere}]\nshading: {model: blinn-phong, ramp: {steps: 3}}\n")
    with pytest.raises(SceneError, match=r"own\.yaml:2:37: shading\.ramp: applies to cel and cel-gooch"):
        load_scene(path, ["render.size=[16, 16]"])


def test_a_sessions_warning_is_at_the_callers_line_too():
    """Session.render sits one call shallower than lighthouse.render: both warn at the caller."""
    with warnings.catch_warnings(record=True) as caught, lighthouse.Session() as session:
        warnings.simplefilter("always")
        session.render(TOON, set={"shading.model": "blinn-phong"}, size=(16, 16))
    assert [w.filename for w in caught if issubclass(w.category, SceneWarning)] == [__file__] * 2
