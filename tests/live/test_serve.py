"""The live page's server: only the page, its script, the image and the event stream are served
(traversal attempts get 404), 127.0.0.1 only, a taken port is a clear error; and the page in a
real browser updates without reloading, shows errors over the last good image, and clears them."""

from __future__ import annotations

import http.client
import json
import socket
from pathlib import Path

import pytest

from lighthouse.errors import SceneError
from lighthouse.live.server import LiveState, serve
from tests.live.browser import WAIT_MS, need_chromium, page_at
from tests.live.watcher import TIMEOUT, Watcher

TRAVERSALS = [
    "/../pyproject.toml",
    "/%2e%2e/%2e%2e/etc/passwd",
    "/static/../../etc/passwd",
    "//etc/passwd",
    "/image.png/../../etc/passwd",
    "/index.html",
    "/static/app.js",
    "/app.js/..%2f..%2fetc%2fpasswd",
    "/.%2e/.%2e/etc/hostname",
    "/..\\..\\etc\\passwd",
]


def get(port: int, path: str) -> tuple[int, bytes, str]:
    conn = http.client.HTTPConnection("127.0.0.1", port, timeout=TIMEOUT)
    conn.putrequest("GET", path, skip_accept_encoding=True)  # the path exactly as written
    conn.endheaders()
    r = conn.getresponse()
    body = r.read() if path != "/events" else r.fp.readline() + r.fp.readline()
    conn.close()
    return r.status, body, r.getheader("Content-Type") or ""


@pytest.fixture
def server():
    state = LiveState()
    srv = serve(state, 0)
    # Bound to the loopback address alone (checked on the socket, not by knocking on other addresses).
    assert srv.socket.getsockname()[0] == "127.0.0.1"
    yield state, srv.server_address[1]
    state.close()
    srv.shutdown()


def test_only_the_page_script_image_and_events_are_served(server):
    state, port = server
    status, body, ctype = get(port, "/")
    assert status == 200 and b"<img" in body and ctype.startswith("text/html")
    assert get(port, "/app.js")[0] == 200
    assert get(port, "/image.png")[0] == 404  # nothing rendered yet
    state.publish(1, b"\x89PNG fake", None, "start: ...")
    assert get(port, "/image.png")[:2] == (200, b"\x89PNG fake")
    status, body, _ = get(port, "/events")
    assert status == 200 and json.loads(body.decode().split("data: ", 1)[1])["version"] == 1
    for path in TRAVERSALS:
        assert get(port, path)[0] == 404, path


def test_a_taken_port_is_a_clear_error():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        s.listen()
        port = s.getsockname()[1]
        with pytest.raises(
            SceneError, match=rf"--serve {port}: cannot listen on 127.0.0.1:{port} .*--serve 0"
        ):
            serve(LiveState(), port)


def test_the_page_updates_live_and_shows_errors_in_a_real_browser(tmp_path):
    need_chromium()
    with Watcher(tmp_path, "--serve", "0") as w:
        address = w.wait_line(lambda s: s.startswith("serving http://127.0.0.1:")).split()[1]
        w.rendered()
        w.watching()
        shader = Path(w.dir / "glsl" / "lib" / "blinn_phong.glsl")
        with page_at(address) as page:
            page.wait_for_function(
                "document.getElementById('render').dataset.version !== undefined", timeout=WAIT_MS
            )
            page.evaluate("window.__same_page = true")  # gone if the page reloads
            first = page.eval_on_selector("#render", "e => e.dataset.version")
            w.edit(shader, "    vec3 H = ", "    vec3 H = 0.5 * ")
            # The version changes when the new image is asked for; wait for it to have loaded too.
            page.wait_for_function(
                f"(e => e.dataset.version !== '{first}' && e.complete && e.naturalWidth > 0)"
                "(document.getElementById('render'))",
                timeout=WAIT_MS,
            )
            assert page.evaluate("window.__same_page") is True
            assert page.eval_on_selector("#render", "e => e.naturalWidth") == 96
            w.edit(shader, "    vec3 H = 0.5 * ", "    vec3 H = oops ")
            page.wait_for_selector("#error.shown", timeout=WAIT_MS)
            assert "blinn_phong.glsl" in page.inner_text("#error")
            w.edit(shader, "    vec3 H = oops ", "    vec3 H = ")
            page.wait_for_selector("#error.shown", state="hidden", timeout=WAIT_MS)
            for path in TRAVERSALS[:3]:
                assert page.request.get(address.rstrip("/") + path, timeout=WAIT_MS).status == 404
        assert w.stop() == 0
