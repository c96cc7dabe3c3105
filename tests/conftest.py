"""Shared fixtures: one real headless OpenGL session for the whole run (never a mock, never a skip)."""

from __future__ import annotations

import signal

import pytest

from lighthouse.errors import ContextError


def pytest_configure(config):
    """Ctrl-C raises in the test run whatever it inherited: a run started with SIGINT ignored (in
    the background of a script, under nohup, by a mutation tool's workers) would otherwise ignore
    the SIGINT the signal tests send to themselves and to their children (an ignored signal stays
    ignored through exec; a handled one is reset to the default, which Python makes its own)."""
    if signal.getsignal(signal.SIGINT) is signal.SIG_IGN:
        signal.signal(signal.SIGINT, signal.default_int_handler)
    # Under mutmut (make mutate) __main__ is mutmut's own script, which a spawned worker process
    # (--jobs, jobs=) would run again from the test's working folder and fail to find its
    # configuration: the workers need nothing of __main__, so they are not given it.
    import __main__

    if "mutmut" in getattr(__main__, "__file__", ""):
        del __main__.__file__


@pytest.fixture(scope="session")
def session():
    from lighthouse.frame import Renderer

    s = Renderer()
    try:
        s.frame  # noqa: B018 - makes the context now, so a missing driver fails loudly here
    except ContextError as exc:
        pytest.fail(f"GL tests need a headless OpenGL context and none could be made: {exc}", pytrace=False)
    # Tests read the last render's coverage (Frame.coverage): each render asks for it.
    s.render = lambda scene: s.draw(scene, coverage=True).image
    yield s
    s.close()


# -- no test may end skipped, xfailed or xpassed (issue #16): each becomes a failure that says so
NO_SKIPS = "tests here never skip (tests/conftest.py): provide what it needs instead"
NO_XFAILS = "tests here are never expected to fail (tests/conftest.py): fix the code or the test"


def _reason(longrepr) -> str:
    """The reason given to the skip (a skip's report holds (path, line, "Skipped: reason"))."""
    reason = longrepr[2] if isinstance(longrepr, tuple) and len(longrepr) == 3 else str(longrepr)
    return reason.removeprefix("Skipped: ")


@pytest.hookimpl(wrapper=True)
def pytest_runtest_makereport(item, call):
    report = yield
    wasxfail = getattr(report, "wasxfail", None)
    if wasxfail is not None:  # xfailed (reported as skipped) or xpassed (reported as passed)
        how = "xfailed" if report.skipped else "xpassed"
        report.outcome, report.longrepr = "failed", f"{how} ({wasxfail or 'no reason'}); {NO_XFAILS}"
        del report.wasxfail
    elif report.skipped:
        report.outcome, report.longrepr = "failed", f"skipped: {_reason(report.longrepr)}; {NO_SKIPS}"
    return report


@pytest.hookimpl(wrapper=True)
def pytest_make_collect_report(collector):
    report = yield
    if report.skipped:  # a module-level pytest.skip() or importorskip()
        report.outcome, report.longrepr = "failed", f"skipped: {_reason(report.longrepr)}; {NO_SKIPS}"
    return report
