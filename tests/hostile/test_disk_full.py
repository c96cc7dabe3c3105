"""A full disk, made real with RLIMIT_FSIZE (a write past the limit fails with EFBIG, as it does
with ENOSPC on a full disk, once SIGXFSZ is ignored): the scene whose image does not fit is one
located line, the existing output stays byte-identical, no temporary file is left, and the good
scenes of the batch, small enough to fit, are written."""

from __future__ import annotations

import os
import resource
import signal
import subprocess
import sys

from tests.hostile.harness import GOOD, ROOT

FSIZE = 4096  # bytes any one file may reach: a 16x16 PNG fits, a 256x256 one does not


def _full_disk() -> None:
    signal.signal(signal.SIGXFSZ, signal.SIG_IGN)  # kept across exec: the write fails instead
    resource.setrlimit(resource.RLIMIT_FSIZE, (FSIZE, FSIZE))


def test_an_image_that_does_not_fit_is_one_error_and_the_old_output_survives(tmp_path):
    for name in ("good_a", "good_b"):
        (tmp_path / f"{name}.yaml").write_text(GOOD)
    (tmp_path / "big.yaml").write_text("render: {size: [256, 256]}\nobjects: [{mesh: sphere}]\n")
    out = tmp_path / "out"
    out.mkdir()
    old = b"the previous render, which must survive"
    (out / "big.png").write_bytes(old)
    env = dict(os.environ, PYTHONPATH=os.pathsep.join([str(ROOT), os.environ.get("PYTHONPATH", "")]))
    run = subprocess.run(
        [
            sys.executable,
            "-m",
            "lighthouse",
            "render",
            "good_a.yaml",
            "big.yaml",
            "good_b.yaml",
            "-o",
            "out/",
        ],
        cwd=tmp_path,
        capture_output=True,
        text=True,
        timeout=120,
        env=env,
        preexec_fn=_full_disk,
    )
    errors = [line for line in run.stderr.splitlines() if line.startswith(("error:", "internal error"))]
    assert run.returncode == 1, run.stderr
    assert len(errors) == 1 and errors[0].startswith("error: big.yaml: cannot write the image: "), run.stderr
    assert "Traceback" not in run.stderr
    assert (out / "big.png").read_bytes() == old
    assert sorted(p.name for p in out.iterdir()) == ["big.png", "good_a.png", "good_b.png"]  # no temp file
