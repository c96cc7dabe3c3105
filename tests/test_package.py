"""The package as a user meets it (issue #25): its name on the package index, every install
instruction naming it, and the example scenes a plain install writes out and renders."""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np
import pytest
import tomllib

import lighthouse
from lighthouse.cli import main
from lighthouse.errors import SceneError

ROOT = Path(__file__).resolve().parents[1]
PIP = re.compile(r"pip install\s+'?\"?([A-Za-z0-9_.\-]+)(\[[a-z,]+\])?")


def test_the_distribution_is_named_as_the_package_says():
    project = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]
    # "lighthouse" on the package index is another project (a service-discovery tool).
    assert project["name"] == lighthouse.DISTRIBUTION == "lighthouse-shader"
    assert project["license"] == "MIT" and (ROOT / "LICENSE").is_file()
    assert "scenes/ASSETS.md" in project["license-files"]  # the CC BY 4.0 model's credit


def _install_lines() -> list[tuple[str, str]]:
    found = []
    files = [ROOT / "README.md", *(ROOT / "docs").rglob("*.md"), *(ROOT / "docs" / "jobs").glob("*")]
    files += [*(ROOT / "lighthouse").rglob("*.py"), ROOT / "scripts" / "smoke-install"]
    for path in files:
        for m in PIP.finditer(path.read_text(encoding="utf-8")):
            found.append((path.relative_to(ROOT).as_posix(), m.group(1)))
    return found


def test_every_install_instruction_names_the_distribution():
    named = [(where, name) for where, name in _install_lines() if name.startswith(("lighthouse", "'light"))]
    assert named, "the README and the --dask error tell users what to install"
    wrong = [(where, name) for where, name in named if name != lighthouse.DISTRIBUTION]
    assert not wrong, wrong


def test_the_check_finds_the_other_projects_name(tmp_path):
    assert PIP.search("pip install 'lighthouse[dask]'").group(1) == "lighthouse"


def test_examples_are_every_file_of_the_scenes_folder(tmp_path):
    written = lighthouse.write_examples(tmp_path / "ex")
    want = sorted(p.relative_to(ROOT / "scenes") for p in (ROOT / "scenes").rglob("*") if p.is_file())
    assert sorted(p.relative_to(tmp_path / "ex") for p in written) == want
    for rel in want:
        assert (tmp_path / "ex" / rel).read_bytes() == (ROOT / "scenes" / rel).read_bytes()


def test_examples_never_replace_a_file_unless_asked(tmp_path, capsys):
    out = tmp_path / "ex"
    out.mkdir()
    (out / "minimal.yaml").write_text("mine\n")
    with pytest.raises(SceneError, match=r"^.*ex/minimal\.yaml: exists: give an empty folder, or --force"):
        lighthouse.write_examples(out)
    assert sorted(p.name for p in out.iterdir()) == ["minimal.yaml"]  # nothing written
    with pytest.raises(SystemExit) as info:
        main(["examples", str(out)])
    err = capsys.readouterr().err
    assert info.value.code == 2 and err.count("\n") == 1 and err.startswith("error: ") and "exists" in err
    with pytest.raises(SystemExit) as info:
        main(["examples", str(out), "--force"])
    assert (
        info.value.code == 0
        and (out / "minimal.yaml").read_bytes() == (ROOT / "scenes/minimal.yaml").read_bytes()
    )


def test_every_example_written_renders_from_its_new_folder(tmp_path):
    """The examples carry every file they name: rendered from the folder they were written to."""
    lighthouse.write_examples(tmp_path / "ex")
    scenes = sorted((tmp_path / "ex").glob("*.yaml"))
    assert len(scenes) >= 20
    with lighthouse.Session(allow_read=()) as session:
        for path in scenes:
            img = session.render(path, size=(32, 24))
            pixels = img.array
            assert pixels.shape[:2] == (24, 32) and np.isfinite(pixels).all(), path.name
            assert pixels[..., :3].max() > 0, path.name  # something is lit
