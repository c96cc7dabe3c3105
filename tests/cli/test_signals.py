"""SIGTERM and SIGINT stop a batch or a sheet through every cleanup: exit 143 or 130, no temporary
file, no partial output; every image present is complete (lighthouse.signals, output/atomic.py)."""

from __future__ import annotations

import os
import shutil
import signal
import subprocess
import sys
from pathlib import Path

import pytest
from PIL import Image

from lighthouse.output.atomic import atomic_path
from lighthouse.signals import Terminated, raised
from tests.helpers import run_cli

ROOT = Path(__file__).parents[2]
SCENE = ROOT / "scenes" / "phong_sphere.yaml"
BATCH = 30
# About 0.25 s a scene with llvmpipe on two busy cores, so most of the batch is still to come
# when the first path is printed.
SLOW = ("--size", "1024x1024", "--set", "render.samples=4")
STATUS = {signal.SIGTERM: (143, "terminated"), signal.SIGINT: (130, "interrupted")}


def assert_complete_pngs(folder: Path, printed: list[str], size: tuple[int, int]) -> None:
    """What is in ``folder`` (hidden files too) is exactly the printed images, each decoding whole:
    a signal waits for the image being written and its line on stdout (render holds it there)."""
    names = sorted(os.listdir(folder))
    listed = {Path(p).name for p in printed}
    assert listed == set(names), (names, printed)
    for name in names:
        with Image.open(folder / name) as im:
            assert im.format == "PNG" and im.size == size
            im.load()  # a truncated file fails here


@pytest.mark.parametrize("jobs", ["1", "2"], ids=["background writer", "two worker processes"])
@pytest.mark.parametrize("signum", [signal.SIGTERM, signal.SIGINT], ids=["SIGTERM", "SIGINT"])
def test_a_signal_mid_batch_leaves_only_complete_images(tmp_path, signum, jobs):
    scenes = tmp_path / "scenes"
    scenes.mkdir()
    for i in range(BATCH):
        shutil.copy(SCENE, scenes / f"s{i:02}.yaml")
    out = tmp_path / "out"
    args = ["render", *sorted(map(str, scenes.iterdir())), "-o", str(out), *SLOW, "--jobs", jobs]
    proc = subprocess.Popen(
        [sys.executable, "-m", "lighthouse", *args],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        cwd=ROOT,
    )
    try:
        first = proc.stdout.readline()  # blocks until the first image is written (or the run ends)
        assert first.strip(), proc.communicate()[1]
        proc.send_signal(signum)
        # Through the same buffered reader: readline may already hold the next lines (two worker
        # processes print close together), which communicate(), reading the pipe itself, would miss.
        # The output is a few lines (no pipe fills): wait first, so that a hang fails here in two
        # minutes rather than blocking the read for ever (a deadlock in the pool's shutdown did).
        proc.wait(timeout=120)
        rest, err = proc.stdout.read(), proc.stderr.read()
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait()
    code, message = STATUS[signum]
    assert proc.returncode == code, err
    assert err.splitlines()[-1] == message
    assert "Traceback" not in err
    printed = [first.strip(), *rest.split()]
    assert len(printed) < BATCH  # the signal stopped the batch
    assert_complete_pngs(out, printed, (1024, 1024))


def test_a_signal_during_the_sheets_cells_leaves_no_sheet(tmp_path, monkeypatch, capsys):
    """In process: the second cell sends SIGTERM to this process; the run exits 143 with nothing written."""
    import lighthouse.frame.renderer as session_module

    render = session_module.Renderer.render
    calls = []

    def render_then_signal(self, scene):
        calls.append(1)
        if len(calls) == 2:
            os.kill(os.getpid(), signal.SIGTERM)
        return render(self, scene)

    monkeypatch.setattr(session_module.Renderer, "render", render_then_signal)
    before = signal.getsignal(signal.SIGTERM)
    monkeypatch.chdir(tmp_path)
    shutil.copy(SCENE, tmp_path / "x.yaml")
    code = run_cli(
        "compare", "x.yaml", "--vary", "shading.model=lambert,phong,gooch", "--size", "16x16", "--json"
    )
    assert code == 143 and len(calls) >= 2
    assert capsys.readouterr().err.splitlines()[-1] == "terminated"
    assert os.listdir(tmp_path) == ["x.yaml"]
    assert signal.getsignal(signal.SIGTERM) is before  # the run's handler is gone


def test_a_signal_while_the_sheet_is_written_waits_for_the_sheet_and_its_table(tmp_path, monkeypatch, capsys):
    from lighthouse.output import sheet_file

    write = sheet_file.write_sheet

    def write_with_signal(sheet, target, fmt):
        os.kill(os.getpid(), signal.SIGINT)  # held: raised once the table is written too
        write(sheet, target, fmt)

    monkeypatch.setattr(sheet_file, "write_sheet", write_with_signal)
    monkeypatch.chdir(tmp_path)
    shutil.copy(SCENE, tmp_path / "x.yaml")
    code = run_cli("compare", "x.yaml", "--vary", "shading.model=lambert", "--size", "16x16", "--json")
    captured = capsys.readouterr()
    assert code == 130 and captured.out.split() == ["x_sheet.png", "x_sheet.json"]
    assert sorted(os.listdir(tmp_path)) == ["x.yaml", "x_sheet.json", "x_sheet.png"]
    with Image.open(tmp_path / "x_sheet.png") as im:
        im.load()


def test_a_held_write_finishes_and_then_the_signal_is_raised(tmp_path):
    target = tmp_path / "table.json"
    with raised(), pytest.raises(Terminated), atomic_path(target) as tmp:
        os.kill(os.getpid(), signal.SIGTERM)
        tmp.write_text("complete\n")  # still runs: the signal waits for the rename
    assert os.listdir(tmp_path) == ["table.json"] and target.read_text() == "complete\n"


def test_a_second_signal_breaks_through_and_the_temporary_file_is_removed(tmp_path):
    with raised(), pytest.raises(KeyboardInterrupt), atomic_path(tmp_path / "image.png") as tmp:
        tmp.write_bytes(b"half")
        os.kill(os.getpid(), signal.SIGINT)  # held
        os.kill(os.getpid(), signal.SIGINT)  # a second: raised now
        tmp.write_bytes(b"never")
    assert os.listdir(tmp_path) == []


def test_any_exception_removes_the_temporary_file_and_keeps_the_old_target(tmp_path):
    target = tmp_path / "keep.png"
    target.write_bytes(b"previous")
    for exc in (RuntimeError("encode failed"), KeyboardInterrupt(), Terminated()):
        with pytest.raises(type(exc)), atomic_path(target) as tmp:
            tmp.write_bytes(b"partial")
            raise exc
    assert os.listdir(tmp_path) == ["keep.png"] and target.read_bytes() == b"previous"
