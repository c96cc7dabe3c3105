"""The boundary itself: a failure no stage expected (a bug) is reported for its scene as
``internal error in <scene>``, exit 1, and the batch, the sheet and the watch go on; --traceback
still raises it."""

from __future__ import annotations

import json

import pytest

from lighthouse.cli import main
from lighthouse.frame.renderer import Renderer
from tests.hostile.harness import GOOD


def run(args, capsys) -> tuple[int, str, str]:
    try:
        main(args)
    except SystemExit as exc:
        code = exc.code if isinstance(exc.code, int) else 1
    out, err = capsys.readouterr()
    return code, out, err


@pytest.fixture
def buggy(monkeypatch):
    """Renderer.draw (every render's way in) raises IndexError for scenes named 'bug' (as a bug in a
    stage would)."""
    real = Renderer.draw

    def draw(self, scene, **asked):
        if scene.name == "bug":
            raise IndexError("index -1 is out of bounds\nfor axis 0")
        return real(self, scene, **asked)

    monkeypatch.setattr(Renderer, "draw", draw)


def test_a_bug_in_one_scene_is_that_scenes_internal_error(tmp_path, capsys, buggy):
    for name in ("a", "bug", "b"):
        (tmp_path / f"{name}.yaml").write_text(GOOD)
    paths = [str(tmp_path / f"{n}.yaml") for n in ("a", "bug", "b")]
    code, _, err = run(["render", *paths, "-o", str(tmp_path / "out") + "/"], capsys)
    assert code == 1
    assert err.strip().splitlines() == [
        f"internal error in {paths[1]}: IndexError: index -1 is out of bounds for axis 0 "
        "(run with --traceback for details)"
    ]
    assert (tmp_path / "out" / "a.png").is_file() and (tmp_path / "out" / "b.png").is_file()


def test_traceback_still_raises(tmp_path, capsys, buggy):
    (tmp_path / "bug.yaml").write_text(GOOD)
    with pytest.raises(IndexError):
        main(["--traceback", "render", str(tmp_path / "bug.yaml"), "-o", str(tmp_path / "x.png")])


def test_a_bug_in_one_cell_is_an_error_tile(tmp_path, capsys, monkeypatch):
    real = Renderer.draw

    def draw(self, scene, **asked):
        if scene.file.scene.shading.model == "lambert":
            raise MemoryError()
        return real(self, scene, **asked)

    monkeypatch.setattr(Renderer, "draw", draw)
    (tmp_path / "s.yaml").write_text(GOOD)
    sheet = tmp_path / "sheet.png"
    args = ["compare", str(tmp_path / "s.yaml"), "--vary", "shading.model=phong,lambert", "-o", str(sheet)]
    code, _, err = run([*args, "--json"], capsys)
    assert code == 1 and sheet.is_file()
    cells = json.loads(sheet.with_suffix(".json").read_text())["cells"]
    assert cells[0]["failed"] is None and cells[1]["failed"].startswith("internal error: MemoryError")
    assert err.strip().splitlines()[-1].startswith("error: cell shading.model=lambert: internal error")


def test_a_bug_under_watch_keeps_the_last_image(tmp_path, monkeypatch):
    from lighthouse.live.renderer import LiveRenderer

    (tmp_path / "s.yaml").write_text(GOOD)
    live = LiveRenderer(tmp_path / "s.yaml", tmp_path / "out.png")
    try:
        assert live.update().ok
        good = (tmp_path / "out.png").read_bytes()
        monkeypatch.setattr(live.session.frame, "render", lambda scene: [][0])
        outcome = live.update({tmp_path / "s.yaml"})
        assert not outcome.ok and outcome.error.startswith("internal error in ")
        assert "IndexError" in outcome.error and (tmp_path / "out.png").read_bytes() == good
        assert "keeping the last good image" in outcome.line
    finally:
        live.close()
