"""Shared fixtures: one real headless OpenGL session for the whole run (never a mock, never a skip)."""

from __future__ import annotations

import pytest

from lighthouse.errors import ContextError


@pytest.fixture(scope="session")
def session():
    from lighthouse.render import Session

    s = Session()
    try:
        s.frame  # noqa: B018 - makes the context now, so a missing driver fails loudly here
    except ContextError as exc:
        pytest.fail(f"GL tests need a headless OpenGL context and none could be made: {exc}", pytrace=False)
    s.frame.keep_coverage = True  # tests read Frame.coverage
    yield s
    s.close()
