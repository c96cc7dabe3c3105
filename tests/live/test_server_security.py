"""The live page is loopback in fact: a request naming any other host (DNS rebinding) is refused
and learns nothing; the image served carries pixels alone; a silent client is dropped after the
stated timeout, and one trickling its request (headers or a /control body) at its deadline; the
event streams and connections, in all and from one address, are bounded, with a clear 503 past
the bound that frees when clients leave; a client that goes away mid-download prints nothing; the
accept loop pauses instead of spinning when out of file descriptors.

Against a real ``lighthouse watch --serve 0`` where the page's contents matter (the scene text in
the PNG, the paths in the event stream), in process where a limit is counted."""

from __future__ import annotations

import io
import logging
import os
import select
import socket
import struct
import subprocess
import sys
import textwrap
import threading
import time
import zlib

import numpy as np
import pytest
from PIL import Image

from lighthouse.live import server as live_server
from lighthouse.live.server import (
    CLIENT_TIMEOUT_S,
    MAX_CONNECTIONS,
    MAX_CONNECTIONS_PER_ADDRESS,
    MAX_EVENT_CLIENTS,
    REQUEST_DEADLINE_S,
    LiveState,
    serve,
)
from tests.live.watcher import ROOT, TIMEOUT, Watcher

PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"
TEXT_CHUNKS = {b"tEXt", b"iTXt", b"zTXt"}
PAGES = ["/", "/app.js", "/image.png", "/events"]


def chunks(png: bytes) -> list[tuple[bytes, bytes]]:
    """(type, data) of every chunk, each CRC checked: the PNG must be well formed."""
    assert png[:8] == PNG_SIGNATURE
    out, at = [], 8
    while at < len(png):
        (length,) = struct.unpack(">I", png[at : at + 4])
        kind, data = png[at + 4 : at + 8], png[at + 8 : at + 8 + length]
        assert struct.unpack(">I", png[at + 8 + length : at + 12 + length])[0] == zlib.crc32(kind + data)
        out.append((kind, data))
        at += 12 + length
    assert out[-1][0] == b"IEND"
    return out


def connect(port: int, timeout: float = TIMEOUT, source: str = "127.0.0.1") -> socket.socket:
    """A client of the server, from ``source``: any of 127.0.0.0/8 is loopback on Linux, so the
    server sees as many client addresses as the test binds."""
    return socket.create_connection(("127.0.0.1", port), timeout=timeout, source_address=(source, 0))


def read_all(s: socket.socket) -> bytes:
    """What the server sends until it closes (bounded by the socket's timeout)."""
    data = b""
    while chunk := s.recv(65536):
        data += chunk
    return data


def request(path: str, host: str | None) -> bytes:
    head = f"GET {path} HTTP/1.1\r\n" + (f"Host: {host}\r\n" if host is not None else "")
    return (head + "Connection: close\r\n\r\n").encode()


def exchange(port: int, path: str, host: str | None) -> tuple[int, bytes, bytes]:
    """(status, headers, body) of one request on a raw socket: the body read until the server
    closes, or for an event stream that is served, up to the end of its first event."""
    with connect(port) as s:
        s.sendall(request(path, host))
        data = b""
        while b"\r\n\r\n" not in data and (chunk := s.recv(65536)):
            data += chunk
        head, _, body = data.partition(b"\r\n\r\n")
        streaming = path == "/events" and head.split()[1] == b"200"
        while not (streaming and b"\n\n" in body) and (chunk := s.recv(65536)):
            body += chunk
    return int(head.split()[1]), head, body


def wrong_hosts(port: int) -> list[str | None]:
    other = port + 1 if port < 65535 else port - 1
    return [
        f"evil.example:{port}",  # a name re-bound to 127.0.0.1
        "evil.example",
        f"127.0.0.1:{other}",
        "127.0.0.1",
        f"localhost.evil.example:{port}",
        f"127.0.0.1:{port}.evil.example",
        None,  # no Host at all
    ]


def good_hosts(port: int) -> list[str]:
    return [f"127.0.0.1:{port}", f"localhost:{port}", f"LocalHost:{port}", f"[::1]:{port}"]


def checkout_env(monkeypatch) -> None:
    """Subprocesses import this checkout's lighthouse, as pytest's pythonpath does here (not a
    copy installed elsewhere)."""
    monkeypatch.setenv("PYTHONPATH", os.pathsep.join(filter(None, [str(ROOT), os.environ.get("PYTHONPATH")])))


@pytest.fixture
def live_watch(tmp_path, monkeypatch):
    """A real watcher serving its page, after its first render: the PNG on disk holds the scene."""
    checkout_env(monkeypatch)
    with Watcher(tmp_path, "--serve", "0") as w:
        address = w.wait_line(lambda s: s.startswith("serving http://127.0.0.1:")).split()[1]
        w.rendered()
        w.watching()
        yield w, int(address.rsplit(":", 1)[1].strip("/"))
        assert w.stop() == 0
        assert not [line for line in w.seen if "Traceback" in line or line.lower().startswith("error")]


def test_wrong_hosts_are_refused_and_learn_nothing(live_watch):
    w, port = live_watch
    # What a page must never leak: the scene's text (in the PNG written to disk) and paths.
    on_disk = chunks(w.out.read_bytes())
    assert any(kind in TEXT_CHUNKS and b"Reference sphere" in data for kind, data in on_disk)
    for host in wrong_hosts(port):
        for path in PAGES:
            status, head, body = exchange(port, path, host)
            assert status == 421, (host, path, head)
            assert len(body) < 200 and body.startswith(b"misdirected request"), (host, path, body)
            for secret in (b"Reference sphere", b"sphere", str(w.dir).encode(), PNG_SIGNATURE, b"data:"):
                assert secret not in head + body, (host, path, secret)
    # Two Host headers (one right, one wrong) are refused too.
    with connect(port) as s:
        s.sendall(f"GET /image.png HTTP/1.1\r\nHost: 127.0.0.1:{port}\r\nHost: evil.example\r\n\r\n".encode())
        assert s.recv(65536).split()[1] == b"421"


def test_the_right_hosts_are_served_and_the_image_has_no_text(live_watch):
    w, port = live_watch
    for host in good_hosts(port):
        status, _, body = exchange(port, "/", host)
        assert status == 200 and b"<img" in body, host
        status, _, body = exchange(port, "/events", host)
        assert status == 200 and body.startswith(b"data: {"), host
    status, head, png = exchange(port, "/image.png", f"127.0.0.1:{port}")
    assert status == 200 and b"Content-Type: image/png" in head
    served = chunks(png)
    assert not [kind for kind, _ in served if kind in TEXT_CHUNKS]
    assert b"sphere" not in png
    kept = [c for c in chunks(w.out.read_bytes()) if c[0] not in TEXT_CHUNKS]
    assert served == kept  # the same image, chunk for chunk, less its text
    assert np.array_equal(np.asarray(Image.open(io.BytesIO(png))), np.asarray(Image.open(w.out)))


def test_a_client_gone_mid_download_leaves_the_terminal_quiet(live_watch):
    w, port = live_watch
    for path in ("/image.png", "/events", "/"):
        s = connect(port)
        s.setsockopt(socket.SOL_SOCKET, socket.SO_LINGER, struct.pack("ii", 1, 0))  # close = reset
        s.sendall(request(path, f"127.0.0.1:{port}"))
        s.recv(16)
        s.close()
    # One more render publishes to every open stream: the reset ones fail then, quietly.
    w.edit(w.scene, "ka: 0.1", "ka: 0.2")
    w.rendered("s.yaml")
    assert exchange(port, "/", f"localhost:{port}")[0] == 200  # still serving
    # (the fixture asserts no traceback, nor any error line, in all the watcher printed)


@pytest.fixture
def server():
    state = LiveState()
    srv = serve(state, 0)
    yield state, srv, srv.server_address[1]
    state.close()
    srv.shutdown()
    srv.server_close()


@pytest.fixture
def gone():
    """An event set each time the server logs a client that went away (the debug line)."""
    seen = threading.Event()
    lines: list[str] = []

    class Catch(logging.Handler):
        def emit(self, record) -> None:
            if "went away" in record.getMessage():  # not the request lines, also debug
                lines.append(record.getMessage())
                seen.set()

    logger = logging.getLogger("lighthouse.live.server")
    handler, level = Catch(logging.DEBUG), logger.level
    logger.addHandler(handler)
    logger.setLevel(logging.DEBUG)
    yield seen, lines
    logger.removeHandler(handler)
    logger.setLevel(level)


def test_a_silent_client_is_dropped_after_the_timeout(server):
    _, _, port = server
    with connect(port) as silent, connect(port) as slow:
        slow.sendall(b"GET / HTTP/1.1\r\nHost: 127.0.0.1")  # half a request, then nothing
        start = time.monotonic()
        assert silent.recv(1) == b""  # closed by the server
        elapsed = time.monotonic() - start
        assert slow.recv(1) == b""
    assert CLIENT_TIMEOUT_S - 0.5 <= elapsed <= CLIENT_TIMEOUT_S + 5.0  # a few seconds, not never


def test_event_streams_are_bounded_and_the_bound_frees_when_one_leaves(server, gone):
    state, _, port = server
    host = f"127.0.0.1:{port}"
    streams = []
    try:
        for _ in range(MAX_EVENT_CLIENTS):
            s = connect(port)
            s.sendall(request("/events", host))
            assert s.recv(4096).startswith(b"HTTP/1.0 200"), len(streams)
            streams.append(s)
        status, _, body = exchange(port, "/events", host)
        assert status == 503 and f"too many live pages open ({MAX_EVENT_CLIENTS} at most)".encode() in body
        assert exchange(port, "/", host)[0] == 200  # the page itself is still served
        leaving = streams.pop()
        leaving.setsockopt(socket.SOL_SOCKET, socket.SO_LINGER, struct.pack("ii", 1, 0))
        leaving.close()
        seen, lines = gone
        seen.clear()
        while not seen.is_set():  # a publish writes to every stream; the reset one fails and frees
            state.publish(state.version + 1, None, None, "a change")
            seen.wait(timeout=0.5)
        assert any("reset" in line.lower() or "broken pipe" in line.lower() for line in lines), lines
        status, _, body = exchange(port, "/events", host)
        assert status == 200 and body.startswith(b"data: {")
    finally:
        for s in streams:
            s.close()


def test_connections_are_bounded_with_a_503_past_the_bound(server):
    _, _, port = server
    # each silent: held until the timeout; from two addresses, as one may hold 48 of the 64
    rest = MAX_CONNECTIONS - MAX_CONNECTIONS_PER_ADDRESS
    held = [connect(port) for _ in range(MAX_CONNECTIONS_PER_ADDRESS)]
    held += [connect(port, source="127.0.0.2") for _ in range(rest)]
    try:
        with connect(port, source="127.0.0.3") as extra:  # an address with none open
            response = read_all(extra)
        assert response.startswith(b"HTTP/1.0 503")
        assert f"too many connections ({MAX_CONNECTIONS} at most)".encode() in response
    finally:
        for s in held:
            s.close()


def test_one_address_cannot_take_every_connection(server, capfd):
    """The cap per client address. All of 127.0.0.0/8 is loopback, so the test connects from
    127.0.0.1 and 127.0.0.2 and the server sees two addresses; a browser is one address (the
    page's own), which the cap leaves room for: 32 streams and its fetches."""
    _, srv, port = server
    host = f"127.0.0.1:{port}"
    held = [connect(port) for _ in range(MAX_CONNECTIONS_PER_ADDRESS)]  # silent until CLIENT_TIMEOUT_S
    try:
        with connect(port) as extra:
            response = read_all(extra)
        assert response.startswith(b"HTTP/1.0 503")
        assert (
            f"too many connections from 127.0.0.1 ({MAX_CONNECTIONS_PER_ADDRESS} at most)".encode()
            in response
        )
        with connect(port, source="127.0.0.2") as other:  # another address is served meanwhile
            other.sendall(request("/", host))
            assert read_all(other).startswith(b"HTTP/1.0 200")
        held.pop().close()  # one leaves: its slot is the same address's again
        deadline = time.monotonic() + CLIENT_TIMEOUT_S / 2
        while srv.connections.counts()[0] >= MAX_CONNECTIONS_PER_ADDRESS and time.monotonic() < deadline:
            time.sleep(0.01)
        assert exchange(port, "/", host)[0] == 200
    finally:
        for s in held:
            s.close()
    assert capfd.readouterr().err == ""


TRICKLERS = 12  # the "few dozen such clients deny the page", one address's share of them


def test_trickling_requests_are_dropped_at_the_deadline_while_a_normal_client_is_served(
    server, capfd, caplog
):
    """The issue's case: one header byte a second never lets the 5 s read timeout fire, so each
    trickler held its connection for as long as it kept trickling. Now each request has
    REQUEST_DEADLINE_S for its line and headers, and a /control body counts within it: all are
    dropped with a 408 at the deadline, and a normal client is served all along. The real
    deadline, waited for once: its margin is a loop step (1 s) and the threads' scheduling."""
    state, _, port = server
    host = f"127.0.0.1:{port}"
    caplog.set_level(logging.DEBUG, logger="lighthouse.live.server")
    heads = [connect(port) for _ in range(TRICKLERS)]
    body = connect(port)
    start = time.monotonic()
    for s in heads:
        s.sendall(f"GET / HTTP/1.1\r\nHost: {host}\r\nX-Slow: ".encode())  # a header never ended
    head = f"POST /control HTTP/1.1\r\nHost: {host}\r\nContent-Type: application/json\r\n"
    body.sendall(f'{head}Content-Length: 64\r\n\r\n{{"seek": 1.'.encode())  # a body never ended
    pending, dropped, served = heads + [body], {}, []
    next_byte = start + 0.5  # between the deadline's whole seconds, never at the instant it falls
    try:
        while pending and time.monotonic() - start < REQUEST_DEADLINE_S + 3:
            ready, _, _ = select.select(pending, [], [], max(0.0, next_byte - time.monotonic()))
            for s in ready:
                dropped[s] = (time.monotonic() - start, read_all(s))
                pending.remove(s)
            if time.monotonic() >= next_byte:
                for s in pending:
                    s.send(b"1")  # one byte a second: never silent for CLIENT_TIMEOUT_S
                asked = time.monotonic()
                served.append((exchange(port, "/", host)[0], time.monotonic() - asked))
                next_byte += 1.0
    finally:
        for s in heads + [body]:
            s.close()
    assert not pending, f"{len(pending)} trickling clients still held after {REQUEST_DEADLINE_S + 3} s"
    for seconds, response in dropped.values():
        assert REQUEST_DEADLINE_S - 0.5 <= seconds <= REQUEST_DEADLINE_S + 1.5, seconds
        assert response.startswith(b"HTTP/1.0 408 Request Timeout"), response
        assert response.endswith(f"not complete within {REQUEST_DEADLINE_S:g} s\n".encode()), response
    # the normal client, every second of the trickle: served, not queued behind the tricklers
    assert [code for code, _ in served] == [200] * len(served) and len(served) >= REQUEST_DEADLINE_S - 1
    assert max(t for _, t in served) < 1.0, served
    assert state.controls.take() == (None, None)  # the cut body asked for nothing
    with connect(port) as s:  # a whole control, sent at once, is taken
        s.sendall(f'{head}Content-Length: 13\r\n\r\n{{"seek": 2.5}}'.encode())
        assert read_all(s).startswith(b"HTTP/1.0 204")
    assert state.controls.take() == (None, 2.5)
    timed_out = [r for r in caplog.records if "timed out" in r.getMessage()]
    assert len(timed_out) == TRICKLERS + 1 and {r.levelno for r in timed_out} == {logging.DEBUG}
    assert capfd.readouterr().err == ""  # dropped without a traceback


def test_a_client_gone_mid_download_is_one_debug_line_and_nothing_on_stderr(server, gone, capfd):
    state, _, port = server
    noise = np.random.default_rng(0).integers(0, 255, (1500, 1500, 3), dtype=np.uint8)
    buf = io.BytesIO()
    Image.fromarray(noise).save(buf, format="PNG", compress_level=0)  # 6.7 MB: more than any buffer
    state.publish(1, buf.getvalue(), None, "start")
    seen, lines = gone
    seen.clear()
    s = socket.socket()
    s.setsockopt(socket.SOL_SOCKET, socket.SO_RCVBUF, 4096)
    s.settimeout(TIMEOUT)
    s.connect(("127.0.0.1", port))
    s.sendall(request("/image.png", f"127.0.0.1:{port}"))
    assert s.recv(64).startswith(b"HTTP/1.0 200")
    s.setsockopt(socket.SOL_SOCKET, socket.SO_LINGER, struct.pack("ii", 1, 0))
    s.close()  # a reset in the middle of the image
    assert seen.wait(timeout=TIMEOUT)
    assert len(lines) == 1 and "\n" not in lines[0]
    err = capfd.readouterr().err
    assert err == "", err


FD_CHILD = textwrap.dedent(
    """
    import os, resource, socket, sys, time
    from lighthouse.live.server import LiveState, serve
    srv = serve(LiveState(), 0)
    print(srv.server_address[1], flush=True)
    soft, hard = resource.getrlimit(resource.RLIMIT_NOFILE)
    resource.setrlimit(resource.RLIMIT_NOFILE, (256, hard))
    held = []
    try:
        while True:
            held.append(os.open(os.devnull, os.O_RDONLY))  # every descriptor taken
    except OSError:
        pass
    sys.stdin.readline()  # the parent's connection waits in the backlog now
    start_cpu, start = time.process_time(), time.monotonic()
    time.sleep(2.0)
    print(f"{(time.process_time() - start_cpu) / (time.monotonic() - start):.3f}", flush=True)
    """
)


def test_out_of_file_descriptors_the_accept_loop_pauses_instead_of_spinning(monkeypatch):
    checkout_env(monkeypatch)
    child = subprocess.Popen(
        [sys.executable, "-c", FD_CHILD], stdin=subprocess.PIPE, stdout=subprocess.PIPE, text=True, cwd=ROOT
    )
    try:
        port = int(child.stdout.readline())
        with connect(port):  # accepted by the kernel; the server cannot take it (EMFILE)
            child.stdin.write("go\n")
            child.stdin.flush()
            cpu_share = float(child.stdout.readline())
        assert cpu_share < 0.3, f"the server used {cpu_share:.0%} of a core while out of descriptors"
    finally:
        child.kill()
        child.wait()


def test_the_limits_are_the_documented_numbers():
    assert (CLIENT_TIMEOUT_S, MAX_EVENT_CLIENTS, MAX_CONNECTIONS, live_server.BACKLOG) == (5.0, 32, 64, 1024)
    assert (REQUEST_DEADLINE_S, MAX_CONNECTIONS_PER_ADDRESS) == (10.0, 48)
    # a deadline shorter than the read timeout would make "silent for 5 s" untrue; a browser's 32
    # pages and its fetches must fit one address's share
    assert REQUEST_DEADLINE_S > CLIENT_TIMEOUT_S and MAX_EVENT_CLIENTS + 6 <= MAX_CONNECTIONS_PER_ADDRESS
