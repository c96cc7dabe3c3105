"""The no-skip rule of tests/conftest.py: a skip or an xfail, wherever it happens, fails the run.
Checked on a throwaway test file, in a pytest subprocess that loads the same conftest."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).parents[1]

CASES = """
import pytest

def test_passes():
    pass

def test_skips():
    pytest.skip("no browser")

@pytest.mark.skipif(True, reason="no table")
def test_skipif():
    pass

@pytest.fixture
def needs():
    pytest.skip("fixture skipped")

def test_fixture_skips(needs):
    pass

@pytest.mark.xfail(reason="known bug")
def test_xfails():
    assert False

@pytest.mark.xfail(reason="known bug")
def test_xpasses():
    pass
"""


def run(tmp_path: Path, **files: str) -> subprocess.CompletedProcess:
    for name, text in files.items():
        (tmp_path / f"{name}.py").write_text(text)
    env = dict(os.environ, PYTEST_DISABLE_PLUGIN_AUTOLOAD="1")
    return subprocess.run(
        [
            sys.executable,
            "-m",
            "pytest",
            "-p",
            "tests.conftest",
            "-p",
            "no:cacheprovider",
            "-rA",
            "--rootdir",
            str(tmp_path),
            str(tmp_path),
        ],
        cwd=ROOT,
        env=env,
        capture_output=True,
        text=True,
        timeout=120,
    )


def test_skips_and_xfails_fail_the_run(tmp_path):
    r = run(tmp_path, test_cases=CASES)
    out = r.stdout + r.stderr
    assert r.returncode == 1, out
    summary = out.strip().splitlines()[-1]
    # the two skips in a test or its fixture's setup are errors; the rest failures; one passes
    assert "3 failed, 1 passed, 2 errors" in summary, out
    assert "skipped" not in summary and "xfailed" not in summary and "xpassed" not in summary, out
    for reason in ("no browser", "no table", "fixture skipped"):
        assert f"skipped: {reason}; tests here never skip" in out, out
    assert "xfailed (known bug); tests here are never expected to fail" in out, out
    assert "xpassed (known bug); tests here are never expected to fail" in out, out


def test_a_module_level_skip_fails_the_run(tmp_path):
    r = run(tmp_path, test_module="import pytest\npytest.skip('no GPU', allow_module_level=True)\n")
    out = r.stdout + r.stderr
    assert r.returncode != 0 and "skipped: no GPU; tests here never skip" in out, out
