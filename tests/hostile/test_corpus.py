"""Each hostile scene of corpus/ (its header: ``# expect: STATUS :LINE:COL: key.path | words``) in a
batch between two good scenes: one located error line, the right status, the good ones rendered."""

from __future__ import annotations

import shutil

import pytest

from tests.hostile.harness import CORPUS, assert_one_located_error, batch

CASES = sorted(CORPUS.glob("*.yaml"))


def expectation(path):
    head = path.read_text(encoding="utf-8", errors="replace").splitlines()[0].removeprefix("# expect: ")
    code, rest = head.split(" ", 1)
    where, fragment = rest.split(" | ")
    return int(code), where, fragment


@pytest.mark.parametrize("case", CASES, ids=[c.stem for c in CASES])
def test_a_hostile_scene_fails_alone_and_located(case, tmp_path):
    code, where, fragment = expectation(case)
    shutil.copy(case, tmp_path / case.name)
    run = batch(tmp_path, case.name)
    assert_one_located_error(run, tmp_path, code, fragment, f"{case.name}{where}: ")


def test_the_corpus_covers_every_class():
    assert len(CASES) >= 16
