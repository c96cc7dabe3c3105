"""Run ``lighthouse`` on hostile input the way a user would: a subprocess, a time bound, and for the
memory-heavy cases an address-space limit (RLIMIT_AS), so a regression fails instead of eating the
machine. A hostile scene runs between two good ones in one batch: both must still render."""

from __future__ import annotations

import os
import resource
import subprocess
import sys
import time
from dataclasses import dataclass
from pathlib import Path

ROOT = Path(__file__).parents[2]
CORPUS = Path(__file__).parent / "corpus"
# A hostile scene's whole batch may take this many times a batch of the same good scenes without
# it, measured in the same run (0.7 s alone here; a shared machine slows both alike): a blow-up
# (minutes) fails, a loaded machine does not. The slowest case, a list of 2 million values stopped
# at the value limit, takes 8 s here against a 0.7 s baseline (11x): 10x failed it in CI, as an
# absolute 10 s had failed another case at 10.7 s under load.
TIME_FACTOR = 30.0
MEMORY_BOUND = (
    4 * 2**30
)  # address space of the process: a good render runs in 4 GiB, not in 3 (Mesa maps much)
GOOD = "render: {size: [16, 16]}\nobjects: [{mesh: sphere}]\n"


@dataclass
class Run:
    code: int
    out: list[str]
    err: list[str]
    seconds: float

    def errors(self) -> list[str]:
        return [line for line in self.err if line.startswith(("error:", "internal error"))]


def _limit(bytes_: int):
    def apply() -> None:
        resource.setrlimit(resource.RLIMIT_AS, (bytes_, bytes_))

    return apply


def lighthouse(*args: str, cwd: Path, memory: int | None = MEMORY_BOUND, timeout: float = 60) -> Run:
    # This checkout's lighthouse, whatever the environment has installed.
    env = dict(os.environ, PYTHONPATH=os.pathsep.join([str(ROOT), os.environ.get("PYTHONPATH", "")]))
    start = time.perf_counter()
    proc = subprocess.run(
        [sys.executable, "-m", "lighthouse", *args],
        cwd=cwd,
        capture_output=True,
        text=True,
        timeout=timeout,
        env=env,
        preexec_fn=_limit(memory) if memory else None,
    )
    took = time.perf_counter() - start
    return Run(proc.returncode, proc.stdout.splitlines(), proc.stderr.splitlines(), took)


def batch(tmp: Path, hostile: str | Path, *extra: str, memory: int | None = MEMORY_BOUND) -> Run:
    """Render good_a, the hostile scene, good_b in one batch into tmp/out/."""
    for name in ("good_a", "good_b"):
        (tmp / f"{name}.yaml").write_text(GOOD)
    return lighthouse(
        "render", "good_a.yaml", str(hostile), "good_b.yaml", "-o", "out/", *extra, cwd=tmp, memory=memory
    )


_baseline: list[float] = []


def baseline_seconds(tmp: Path) -> float:
    """A batch of the good scenes alone, timed once a session (the slower of two runs)."""
    if not _baseline:
        folder = tmp / "baseline"
        folder.mkdir(exist_ok=True)
        for name in ("good_a", "good_b"):
            (folder / f"{name}.yaml").write_text(GOOD)
        runs = [
            lighthouse("render", "good_a.yaml", "good_b.yaml", "-o", "out/", cwd=folder) for _ in range(2)
        ]
        assert all(r.code == 0 for r in runs), runs[0].err
        _baseline.append(max(r.seconds for r in runs))
    return _baseline[0]


def within_bound(run: Run, tmp: Path) -> bool:
    return run.seconds < TIME_FACTOR * baseline_seconds(tmp)


def assert_one_located_error(run: Run, tmp: Path, code: int, fragment: str, where: str | None = None) -> str:
    """The batch's status, exactly one ``error:`` line (for the hostile scene, naming ``where``
    and containing ``fragment``), no internal error, the good scenes written, within the bound."""
    errors = run.errors()
    assert run.code == code, (run.code, run.err)
    assert len(errors) == 1, run.err
    line = errors[0]
    assert line.startswith("error: "), line
    assert fragment in line, line
    if where is not None:
        assert line.startswith(f"error: {where}"), line
    assert (tmp / "out" / "good_a.png").is_file() and (tmp / "out" / "good_b.png").is_file(), run.out
    assert within_bound(run, tmp), (run.seconds, baseline_seconds(tmp))
    assert not any("Traceback" in e for e in run.err), run.err
    return line
