"""A page of the live server in Debian's headless Chromium (playwright), for the browser tests;
the test fails (never skips) where the browser is missing."""

from __future__ import annotations

import shutil
from collections.abc import Iterator
from contextlib import contextmanager

import pytest

from tests.live.watcher import TIMEOUT

CHROMIUM = shutil.which("chromium") or shutil.which("chromium-browser")
WAIT_MS = int(TIMEOUT * 1000)  # the browser's waits: only a real failure reaches them


def need_chromium() -> None:
    if CHROMIUM is None:
        pytest.fail("the browser test needs Debian's chromium: run ./scripts/ensure-browser", pytrace=False)


@contextmanager
def chromium() -> Iterator:
    """Debian's headless Chromium driven by playwright, closed after (the live and docs tests)."""
    from playwright.sync_api import sync_playwright

    with sync_playwright() as p:
        browser = p.chromium.launch(
            executable_path=CHROMIUM, args=["--no-sandbox", "--headless=new"], timeout=WAIT_MS
        )
        try:
            yield browser
        finally:
            browser.close()


def new_page(browser):
    """A page of ``browser`` whose every wait is bounded by WAIT_MS."""
    page = browser.new_page()
    page.set_default_timeout(WAIT_MS)
    return page


@contextmanager
def page_at(address: str) -> Iterator:
    """A browser page opened at ``address``, every wait bounded by WAIT_MS; closed after."""
    with chromium() as browser:
        page = new_page(browser)
        page.goto(address, timeout=WAIT_MS)
        yield page
