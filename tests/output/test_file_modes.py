"""Output files get the mode the umask gives a new file (0644 under umask 022, 0640 under 027), not
the 0600 of a temporary file; a file being replaced gets that mode too, whatever mode it had."""

from __future__ import annotations

import os
import stat
from pathlib import Path

import numpy as np
import pytest

from lighthouse.output.atomic import atomic_path
from lighthouse.output.images import save_png, write_exr
from tests.helpers import run_cli

SCENES = Path(__file__).parents[2] / "scenes"
MODES = {0o022: 0o644, 0o027: 0o640}


@pytest.fixture(params=sorted(MODES), ids=lambda m: f"umask{m:03o}")
def umask(request):
    """Run the test under this umask (process-wide, so restored whatever happens)."""
    old = os.umask(request.param)
    try:
        yield request.param
    finally:
        os.umask(old)


def mode(path: Path) -> int:
    return stat.S_IMODE(path.stat().st_mode)


def assert_modes(paths, umask: int) -> None:
    got = {Path(p).name: oct(mode(Path(p))) for p in paths}
    assert got == {Path(p).name: oct(MODES[umask]) for p in paths}
    leftovers = {p.name for p in Path(paths[0]).parent.iterdir() if p.name.startswith(".")}
    assert not leftovers  # no temporary file stays behind


def pixels() -> np.ndarray:
    return np.linspace(0, 255, 8 * 6 * 3).astype(np.uint8).reshape(6, 8, 3)


def test_png_and_exr_writers(umask, tmp_path):
    save_png(pixels(), tmp_path / "a.png")
    write_exr(np.ones((6, 8, 4), np.float32), tmp_path / "a.exr")
    assert_modes([tmp_path / "a.png", tmp_path / "a.exr"], umask)


def test_atomic_text_files(umask, tmp_path):
    with atomic_path(tmp_path / "table.json") as tmp:
        tmp.write_text("{}\n")
    assert_modes([tmp_path / "table.json"], umask)


def test_a_replaced_file_gets_the_umask_mode_not_its_old_one(umask, tmp_path):
    for old_mode in (0o600, 0o755):
        target = tmp_path / "a.png"
        target.write_bytes(b"old")
        target.chmod(old_mode)
        save_png(pixels(), target)
        assert mode(target) == MODES[umask] and target.read_bytes() != b"old"


def test_a_failed_write_leaves_the_old_file_and_no_temporary(umask, tmp_path):
    target = tmp_path / "a.json"
    target.write_text("old\n")
    with pytest.raises(RuntimeError), atomic_path(target) as tmp:
        tmp.write_text("half")
        raise RuntimeError
    assert target.read_text() == "old\n" and [p.name for p in tmp_path.iterdir()] == ["a.json"]


def test_bench_tables_chart_and_detail_table(umask, tmp_path, monkeypatch):
    from lighthouse.benchmark import detail_table, report

    row = {"model": "phong", "light": "point", "size": 64, "precision": "vertex", "detail": 3}
    rows = [{**row, "draw_ms": 1.0 + i, "rmse_steps": 2.0 - i, "triangles": 80 * 4**i} for i in range(2)]
    written = [*report.write_tables(rows, {}, {"cpu_count": 2}, tmp_path), report.chart(rows, {}, tmp_path / "bench.png")]
    assert_modes(written, umask)
    monkeypatch.setattr(detail_table, "TABLE_PATH", tmp_path / "data" / "detail_table.json")
    assert_modes([Path(detail_table.write({}, {"cpu_count": 2}))], umask)


def test_render_compare_and_schema_outputs_through_the_cli(umask, tmp_path):
    png, exr = tmp_path / "ball.png", tmp_path / "ball.exr"
    for out in (png, exr):
        assert run_cli("render", str(SCENES / "minimal.yaml"), "-o", str(out), "--size", "24x16") == 0
    sheet = tmp_path / "sheet.png"
    assert run_cli("compare", str(png), str(png), "--diff", "--json", "-o", str(sheet)) == 0
    assert run_cli("compare", str(png), str(png), "--format", "exr", "-o", str(tmp_path / "sheet.exr")) == 0
    assert run_cli("schema", "-o", str(tmp_path / "scene.schema.json")) == 0
    written = [png, exr, sheet, sheet.with_suffix(".json"), tmp_path / "sheet.exr", tmp_path / "scene.schema.json"]
    assert_modes(written, umask)
