"""Every invalid scene in ``invalid/`` gives exactly its expected one-line error (the file's first
line, ``# error: ...``), exit status 2, no traceback, and no output file written or overwritten."""

from __future__ import annotations

import sys
from pathlib import Path

import pytest

from lighthouse.cli import main

CASES = sorted((Path(__file__).parent / "invalid").glob("*.yaml"))


def run_cli(args: list[str], capsys) -> tuple[int, str, str]:
    try:
        main(args)
    except SystemExit as exc:
        code = exc.code if isinstance(exc.code, int) else 1
    else:  # pragma: no cover - main always exits
        code = 0
    out, err = capsys.readouterr()
    return code, out, err


def expected_error(path: Path) -> str:
    first = path.read_text().splitlines()[0]
    assert first.startswith("# error: "), f"{path.name}: first line must be '# error: <message>'"
    return first[len("# error: ") :]


@pytest.mark.parametrize("case", CASES, ids=[c.stem for c in CASES])
def test_invalid_scene_gives_its_error_and_writes_nothing(case, capsys, tmp_path, monkeypatch):
    monkeypatch.chdir(case.parent)  # messages name the scene as it was given: relative
    out = tmp_path / "out.png"
    code, stdout, stderr = run_cli(["render", case.name, "-o", str(out)], capsys)
    assert code == 2
    assert stderr.splitlines() == [f"error: {expected_error(case)}"]
    assert "Traceback" not in stderr and stdout == ""
    assert not out.exists()


def test_an_existing_output_is_not_overwritten_by_a_bad_scene(capsys, tmp_path, monkeypatch):
    case = CASES[0]
    monkeypatch.chdir(case.parent)
    out = tmp_path / "keep.png"
    out.write_bytes(b"previous render")
    code, _, _ = run_cli(["render", case.name, "-o", str(out)], capsys)
    assert code == 2 and out.read_bytes() == b"previous render"
    assert [p.name for p in tmp_path.iterdir()] == ["keep.png"]  # no temporary file left behind


def test_traceback_flag_shows_the_traceback(capsys, monkeypatch, tmp_path):
    case = Path(__file__).parent / "invalid" / "bad_model.yaml"
    monkeypatch.chdir(case.parent)
    from lighthouse.errors import SceneError

    with pytest.raises(SceneError):
        main(["--traceback", "render", case.name, "-o", str(tmp_path / "x.png")])


def test_bad_set_override_is_located_at_the_option(capsys, tmp_path):
    scene = Path(__file__).parents[2] / "scenes" / "minimal.yaml"
    code, _, err = run_cli(
        ["render", str(scene), "-o", str(tmp_path / "x.png"), "--set", "shading.model=phongg"], capsys
    )
    assert code == 2
    assert err.strip() == (
        "error: --set shading.model: shading.model: 'phongg' is not one of lambert, "
        "half-lambert, phong, blinn-phong, cel, gooch, cel-gooch, physical, custom (did you mean 'phong'?)"
    )
    code, _, err = run_cli(["render", str(scene), "--set", "objects[3].scale=2"], capsys)
    assert code == 2 and err.strip() == "error: --set objects[3].scale: objects has 1 items, no [3]"
    assert sys.exc_info() == (None, None, None)
