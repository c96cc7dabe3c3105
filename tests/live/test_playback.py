"""watch --serve playing an animated scene: the clock the page controls (play, pause, scrub,
looping over the duration), the /control endpoint (JSON from the page's own origin, loopback
names only), the frame the watcher shows being the scene at the clock's time, and the page's
buttons and slider in a real browser."""

from __future__ import annotations

import http.client
import io
import json

import numpy as np
import pytest
from PIL import Image

from lighthouse.live.playback import Clock, parse_control
from lighthouse.live.server import LiveState, serve
from tests.helpers import run_cli
from tests.live.watcher import TIMEOUT


class FakeTime:
    def __init__(self) -> None:
        self.t = 100.0

    def __call__(self) -> float:
        return self.t


def test_the_clock_plays_pauses_scrubs_and_loops():
    now = FakeTime()
    clock = Clock(fps=4, duration=2.0, now=now)
    assert not clock.advance() and clock.time == 0  # paused: time stands
    assert clock.apply(True, None) and not clock.apply(True, None)  # the page learns of a change only
    now.t += 0.2  # under a frame (0.25 s): the frame shown is still due
    assert not clock.advance() and clock.time == 0
    now.t += 0.3
    assert clock.advance() and clock.time == pytest.approx(0.5) and clock.frame == 2
    now.t += 1.75
    assert clock.advance() and clock.time == pytest.approx(0.25)  # 2.25 s loops to 0.25
    assert clock.apply(None, 3.5) and clock.time == 1.5  # a scrub past the end wraps too
    assert clock.apply(False, None)
    now.t += 5
    assert not clock.advance() and clock.time == 1.5
    assert clock.message() == {"time": 1.5, "frame": 6, "fps": 4, "duration": 2.0, "playing": False}


@pytest.mark.parametrize(
    "body, expected",
    [
        ({"play": True}, (True, None)),
        ({"seek": 1}, (None, 1.0)),
        ({"play": False, "seek": 0.5}, (False, 0.5)),
    ],
)
def test_control_requests_parse(body, expected):
    assert parse_control(body) == expected


@pytest.mark.parametrize("body", [{}, [], {"play": 1}, {"seek": -1}, {"seek": True}, {"stop": True}, "play"])
def test_bad_control_requests_are_refused(body):
    with pytest.raises(ValueError):
        parse_control(body)


def post(port: int, body: bytes, headers: dict, path: str = "/control") -> int:
    conn = http.client.HTTPConnection("127.0.0.1", port, timeout=TIMEOUT)
    conn.request("POST", path, body=body, headers=headers)
    status = conn.getresponse().status
    conn.close()
    return status


@pytest.fixture
def server():
    state = LiveState()
    srv = serve(state, 0)
    yield state, srv.server_address[1]
    state.close()
    srv.shutdown()


def test_the_page_controls_the_clock_and_nothing_else_can(server):
    state, port = server
    here = f"127.0.0.1:{port}"
    js = {"Content-Type": "application/json", "Host": here}
    assert post(port, b'{"play": true}', {**js, "Origin": f"http://{here}"}) == 204
    assert post(port, b'{"seek": 1.25}', js) == 204  # no Origin (not a browser): loopback still
    assert state.controls.take() == (True, 1.25) and state.controls.take() == (None, None)
    refused = [
        (b'{"play": true}', {**js, "Origin": "http://evil.example"}, 403),  # another site's page
        (b'{"play": true}', {**js, "Content-Type": "text/plain"}, 415),  # a form or beacon
        (b'{"play": true}', {**js, "Host": f"evil.example:{port}"}, 421),  # DNS rebinding
        (b'{"seek": ' + b"1" * 300 + b"}", js, 413),
        (b'{"seek": "soon"}', js, 400),
        (b"not json", js, 400),
    ]
    for body, headers, status in refused:
        assert post(port, body, headers) == status, headers
    assert post(port, b'{"play": true}', js, "/image.png") == 404
    assert state.controls.take() == (None, None)  # none of them reached the clock
    state.publish(
        1, b"\x89PNG", None, "t = 0", {"time": 0.0, "frame": 0, "fps": 4, "duration": 2, "playing": False}
    )
    assert json.loads(state.message())["clock"]["fps"] == 4


ANIMATED = """\
time: {fps: 4, duration: 2}
camera: {position: [0, 0, 5], target: [0, 0, 0], fov: 40}
lights: [{type: point, position: [2, 2, 3]}]
objects: [{name: ball, mesh: sphere, detail: 24}]
render: {size: [48, 48]}
animate:
  - {key: objects.ball.translate, keys: [[0, [-0.8, 0, 0]], [2, [0.8, 0, 0]]]}
"""


def test_the_watcher_shows_the_frame_at_the_clocks_time(tmp_path):
    from lighthouse.live.renderer import LiveRenderer

    scene = tmp_path / "ball.yaml"
    scene.write_text(ANIMATED)
    assert run_cli("render", str(scene), "--time", "0.75", "-o", str(tmp_path / "t.png")) == 0
    with Image.open(tmp_path / "t.png") as im:
        expected = np.asarray(im.convert("RGB")).astype(int)
    live = LiveRenderer(scene, tmp_path / "out.png")
    live.keep_png = True
    try:
        assert live.update().ok and live.clock.duration == 2.0
        start = np.asarray(Image.open(io.BytesIO(live.png)).convert("RGB")).astype(int)
        assert live.tick() is None  # paused, nothing asked: the frame shown is due
        assert live.tick(seek=0.75).ok and live.clock.frame == 3
        shown = np.asarray(Image.open(io.BytesIO(live.png)).convert("RGB")).astype(int)
        # the page's PNG is encoded on the CPU, render's on the GPU: the same within one step
        assert np.abs(shown - expected).max() <= 1
        assert np.abs(start - expected).max() > 50  # time 0 is another picture: the seek showed t
        scene.write_text(ANIMATED.replace("[2, 2, 3]", "[-2, 2, 3]"))
        assert live.update({scene.resolve()}).ok and live.clock.time == 0.75  # an edit keeps the time
    finally:
        live.close()


def events(port: int):
    """The event stream's messages, as they come."""
    conn = http.client.HTTPConnection("127.0.0.1", port, timeout=TIMEOUT)
    conn.request("GET", "/events")
    response = conn.getresponse()  # kept: collected, it would close the stream
    while True:
        line = response.fp.readline()
        if not line:
            return
        if line.startswith(b"data: "):
            yield json.loads(line[len(b"data: ") :])


def test_watch_serve_plays_the_world_scenes_rig_as_the_page_asks(tmp_path):
    from tests.live.watcher import Watcher

    with Watcher(tmp_path, "--serve", "0", scene="world.yaml") as w:
        port = int(
            w.wait_line(lambda s: s.startswith("serving http://127.0.0.1:")).rsplit(":", 1)[1].strip("/")
        )
        w.rendered()
        w.watching()
        js = {"Content-Type": "application/json", "Host": f"127.0.0.1:{port}"}
        stream = events(port)
        assert next(stream)["clock"] == {
            "time": 0.0,
            "frame": 0,
            "fps": 24,
            "duration": 4.0,
            "playing": False,
        }
        assert post(port, b'{"seek": 2.5}', js) == 204
        shown = next(m for m in stream if m["clock"]["time"] == 2.5)
        assert (
            shown["clock"]["frame"] == 60
            and shown["error"] is None
            and shown["line"].startswith("t = 2.500 s")
        )
        assert post(port, b'{"play": true}', js) == 204
        # moving on in real time from 2.5 s, a frame (1/24 s) or more a step
        next(m for m in stream if m["clock"]["playing"] and m["clock"]["time"] >= 2.5 + 1 / 24)
        assert post(port, b'{"play": false}', js) == 204
        next(m for m in stream if not m["clock"]["playing"])
        assert w.stop() == 0


def test_the_page_plays_pauses_and_scrubs_in_a_real_browser(tmp_path):
    from tests.live.browser import need_chromium, page_at
    from tests.live.watcher import Watcher

    need_chromium()
    with Watcher(tmp_path, "--serve", "0", scene="world.yaml") as w:
        address = w.wait_line(lambda s: s.startswith("serving http://127.0.0.1:")).split()[1]
        w.rendered()
        w.watching()
        with page_at(address) as page:
            page.wait_for_selector("#controls:not([hidden])")  # an animated scene: the controls show
            assert page.inner_text("#play") == "play" and page.get_attribute("#scrub", "max") == "4"
            page.click("#play")
            page.wait_for_function("document.getElementById('play').textContent === 'pause'")
            page.wait_for_function("Number(document.getElementById('controls').dataset.time) > 0.2")
            page.click("#play")
            page.wait_for_function("document.getElementById('play').textContent === 'play'")
            before = page.eval_on_selector("#render", "e => e.dataset.version")
            page.eval_on_selector("#scrub", "e => { e.value = '2.5'; e.dispatchEvent(new Event('input')); }")
            page.wait_for_function("document.getElementById('controls').dataset.time === '2.5'")
            assert "frame 60" in page.inner_text("#time")
            page.wait_for_function(  # the frame at 2.5 s asked for and loaded
                f"(e => e.dataset.version !== '{before}' && e.complete && e.naturalWidth > 0)"
                "(document.getElementById('render'))"
            )
        assert w.stop() == 0
