"""The documentation site as a reader gets it: built strictly from docs/ (``make docs``), served
on 127.0.0.1 and every page opened in Debian's headless Chromium (playwright), which must find
no script error, no image that did not load and no internal link or anchor that leads nowhere.
The browser is missing: the test fails, naming scripts/ensure-browser (never a skip)."""

from __future__ import annotations

import functools
import os
import subprocess
import sys
import threading
import urllib.error
import urllib.request
from collections.abc import Iterator
from dataclasses import dataclass
from http.server import SimpleHTTPRequestHandler, ThreadingHTTPServer
from pathlib import Path
from urllib.parse import urldefrag, urlsplit

import numpy as np
import pytest
from PIL import Image

from tests.live.browser import WAIT_MS, chromium, need_chromium, new_page

ROOT = Path(__file__).parents[2]
BUILD_TIMEOUT = 600  # seconds; the build takes about 15 here (the gallery's renders are half)


@pytest.fixture(scope="session")
def site(tmp_path_factory) -> Path:
    """The site built once for the session as ``make docs`` builds it (--strict: a warning fails)."""
    out = tmp_path_factory.mktemp("docs") / "site"
    run = subprocess.run(
        [sys.executable, "-m", "mkdocs", "build", "--strict", "-f", str(ROOT / "mkdocs.yml"), "-d", str(out)],
        cwd=ROOT,
        capture_output=True,
        text=True,
        timeout=BUILD_TIMEOUT,
        env={**os.environ, "NO_MKDOCS_2_WARNING": "1"},
    )
    assert run.returncode == 0, f"mkdocs build --strict failed:\n{run.stdout}{run.stderr}"
    return out


class _Quiet(SimpleHTTPRequestHandler):
    def log_message(self, format, *args) -> None:  # the test reports what failed, not every request
        pass


@pytest.fixture(scope="session")
def served(site) -> Iterator[str]:
    """The site's address on a local server, for as long as the session runs."""
    server = ThreadingHTTPServer(("127.0.0.1", 0), functools.partial(_Quiet, directory=str(site)))
    thread = threading.Thread(target=server.serve_forever, daemon=True)
    thread.start()
    try:
        yield f"http://127.0.0.1:{server.server_port}"
    finally:
        server.shutdown()
        server.server_close()
        thread.join()


@dataclass
class Visit:
    """What the browser saw on one page."""

    errors: list[str]  # console errors, page errors, failed requests
    images: list[dict]  # {src, ok}
    links: list[str]  # every <a href>, absolute
    ids: set[str]  # the anchors a link may name


# What a page holds, read in one call: its images (loaded or not), its links and its anchors.
CONTENTS = """() => ({
  images: Array.from(document.images, i => ({src: i.currentSrc || i.src, ok: i.complete && i.naturalWidth > 0})),
  links: Array.from(document.querySelectorAll('a[href]'), a => a.href),
  ids: Array.from(document.querySelectorAll('[id], a[name]'), e => e.id || e.getAttribute('name')),
})"""


def page_path(url: str) -> str:
    """A page's path as one key: /x/ and /x/index.html are the same page."""
    path = urlsplit(url).path
    return path.removesuffix("index.html")


def failed(request) -> bool:
    """A request that failed, not one the next page's navigation cancelled (the search worker's)."""
    return request.failure != "net::ERR_ABORTED"


@pytest.fixture(scope="session")
def visits(site, served) -> dict[str, Visit]:
    """Every HTML page of the built site opened in one headless Chromium, by its path."""
    need_chromium()
    pages = sorted(p.relative_to(site).as_posix() for p in site.rglob("*.html"))
    seen: dict[str, Visit] = {}
    with chromium() as browser:
        page = new_page(browser)
        errors: list[str] = []  # the current page's
        page.on("console", lambda m: m.type == "error" and errors.append(f"console: {m.text}"))
        page.on("pageerror", lambda e: errors.append(f"page error: {e}"))
        page.on("requestfailed", lambda r: failed(r) and errors.append(f"failed: {r.url} {r.failure}"))
        page.on("response", lambda r: r.status >= 400 and errors.append(f"{r.status}: {r.url}"))
        for n, rel in enumerate(pages):
            errors.clear()
            page.goto(f"{served}/{rel}", wait_until="load", timeout=WAIT_MS)
            if n == 0:  # the search index (the same for every page) loads after the page: once
                page.wait_for_load_state("networkidle", timeout=WAIT_MS)
            held = page.evaluate(CONTENTS)
            seen[page_path(f"/{rel}")] = Visit(list(errors), held["images"], held["links"], set(held["ids"]))
    return seen


def test_the_site_has_every_page_of_the_nav(site):
    import yaml

    def pages(nav) -> Iterator[str]:
        for item in nav:
            value = next(iter(item.values())) if isinstance(item, dict) else item
            yield from pages(value) if isinstance(value, list) else [value]

    def built(page: str) -> Path:
        return site / ("index.html" if page == "index.md" else page.removesuffix(".md") + "/index.html")

    nav = list(pages(yaml.safe_load((ROOT / "mkdocs.yml").read_text())["nav"]))
    assert "api.md" in nav and "gallery.md" in nav
    missing = [page for page in nav if not built(page).is_file()]
    assert not missing, f"nav pages not built: {missing}"


def test_every_page_opens_with_no_script_error(visits):
    broken = {path: v.errors for path, v in visits.items() if v.errors}
    assert not broken, f"errors in the browser: {broken}"


def test_every_image_of_every_page_loads(visits):
    broken = {path: [i["src"] for i in v.images if not i["ok"]] for path, v in visits.items()}
    broken = {path: srcs for path, srcs in broken.items() if srcs}
    assert not broken, f"images that did not load: {broken}"
    assert sum(len(v.images) for v in visits.values()) > 0


def status(url: str) -> int:
    try:
        with urllib.request.urlopen(url, timeout=WAIT_MS / 1000) as response:
            return response.status
    except urllib.error.HTTPError as exc:
        return exc.code


def test_every_internal_link_and_anchor_resolves(visits, served):
    targets: dict[str, set[str]] = {}  # link (no fragment) -> the pages that have it
    missing_anchors = []
    for path, visit in visits.items():
        for link in visit.links:
            if not link.startswith(served + "/"):
                continue  # another origin: not this site's to check
            url, fragment = urldefrag(link)
            targets.setdefault(url, set()).add(path)
            target = visits.get(page_path(url))
            if fragment and target is not None and fragment not in target.ids:
                missing_anchors.append(f"{path} -> {link}")
    broken = {url: sorted(pages) for url, pages in targets.items() if status(url) != 200}
    assert not broken, f"internal links that do not answer 200 (link: pages): {broken}"
    assert not missing_anchors, f"links to an anchor the page does not have: {missing_anchors}"
    assert len(targets) > len(visits)  # the nav alone links every page from every page


def test_the_gallery_shows_every_example_scene_rendered(visits):
    import lighthouse

    scenes = [f.stem for f in lighthouse.example_files() if f.suffix == ".yaml" and f.parent == Path(".")]
    shown = {Path(urlsplit(i["src"]).path).stem for i in visits["/gallery/"].images if i["ok"]}
    assert set(scenes) <= shown, f"example scenes missing from the gallery: {sorted(set(scenes) - shown)}"


def test_the_gallery_command_makes_the_gallery_image(site, tmp_path):
    """The command printed above an image makes the same pixels: the gallery renders each scene at
    its own size, as the command does."""
    from lighthouse.examples import examples_dir

    run = subprocess.run(
        [sys.executable, "-m", "lighthouse", "render", "minimal.yaml", "-o", str(tmp_path / "minimal.png")],
        cwd=examples_dir(),
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert run.returncode == 0, run.stderr
    with Image.open(tmp_path / "minimal.png") as made, Image.open(site / "gallery" / "minimal.png") as shown:
        assert np.array_equal(np.asarray(made), np.asarray(shown))


def test_the_api_reference_has_every_public_name(visits):
    """Each name of the lazy table has its entry (an anchor) on the reference page; mkdocstrings
    leaves out a listed member that does not exist without a word, so the page is read here."""
    import lighthouse

    wanted = {
        f"lighthouse.{module}.{name}" for module, names in lighthouse._MODULES.items() for name in names
    }
    assert not wanted - visits["/api/"].ids, (
        f"missing from the API reference: {sorted(wanted - visits['/api/'].ids)}"
    )
