"""The live page: a small HTTP server on 127.0.0.1 serving one page, its script, the current image
and a server-sent event stream; nothing else of the disk is reachable (exact paths only). An
animated scene's page also posts play, pause and scrub to ``/control`` (JSON from this origin).

Loopback in fact, not only in its address: a request whose Host is not this server's loopback
name and port is refused, so that a web page whose name was re-bound to 127.0.0.1 (DNS
rebinding) reads nothing. The image carries pixels alone (the scene text a PNG written by render
keeps is stripped). Every connection has a timeout on each read and a thread; each request a
deadline for all it reads (lighthouse/live/connections.py), so a client trickling its headers is
dropped with a 408; the connections in all, from each address, and the event streams are
bounded; a client that goes away or is dropped is a debug line, never a traceback."""

from __future__ import annotations

import contextlib
import errno
import io
import json
import logging
import socket
import struct
import sys
import threading
import time
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer
from importlib import resources

from lighthouse.errors import SceneError
from lighthouse.live.connections import ConnectionSlots, DeadlineReader
from lighthouse.live.playback import Controls, parse_control

STATIC = {
    "/": ("index.html", "text/html; charset=utf-8"),
    "/app.js": ("app.js", "text/javascript; charset=utf-8"),
}
CLIENT_TIMEOUT_S = 5.0  # a client silent (or not reading) this long is dropped
# A request's line, headers and /control body, all together, from when the server waits for it:
# a browser sends them in one packet; a client trickling them is cut here (408), not at 5 s a byte.
REQUEST_DEADLINE_S = 10.0
MAX_EVENT_CLIENTS = 32  # open event streams (one per open page); more get a 503
MAX_CONNECTIONS = 64  # connections at once, each a thread; more get a 503 from the accept loop
# From one client address (all of 127.0.0.0/8 is loopback): room for the 32 pages' streams and a
# browser's 6 fetches at once, and 16 of the 64 always left to the other addresses.
MAX_CONNECTIONS_PER_ADDRESS = 48
BACKLOG = 1024  # connections the kernel queues before accept (capped by net.core.somaxconn)
KEEPALIVE_S = 10.0  # an event stream's comment line when nothing changed, so a dead peer shows
ACCEPT_BACKOFF_S = (0.05, 1.0)  # out of file descriptors: the accept loop's first and longest pause
HOSTS = ("127.0.0.1", "localhost", "[::1]")
TEXT_CHUNKS = {b"tEXt", b"iTXt", b"zTXt"}
PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"
MAX_CONTROL_BYTES = 256  # a control request is {"play": true} or {"seek": 1.25}

log = logging.getLogger(__name__)


def pixels_only(png: bytes) -> bytes:
    """``png`` without its text chunks (render embeds the scene in one): the page needs pixels.
    Bytes that are not a PNG pass unchanged; a truncated chunk ends the image there."""
    if not png.startswith(PNG_SIGNATURE):
        return png
    out, at = [PNG_SIGNATURE], len(PNG_SIGNATURE)
    while at + 8 <= len(png):
        (length,) = struct.unpack(">I", png[at : at + 4])
        end = at + 12 + length
        if end > len(png):
            break
        if png[at + 4 : at + 8] not in TEXT_CHUNKS:
            out.append(png[at:end])
        at = end
    return b"".join(out)


class LiveState:
    """What the page shows, shared with the render thread under a condition variable."""

    def __init__(self) -> None:
        self.cond = threading.Condition()
        self.version = 0
        self.png: bytes | None = None
        self.error: str | None = None
        self.line = ""
        self.clock: dict | None = None  # an animated scene's clock (lighthouse/live/playback.py)
        self.controls = Controls()  # what the page asked for: play, pause, a time
        self.closed = False

    def publish(
        self, version: int, png: bytes | None, error: str | None, line: str, clock: dict | None = None
    ) -> None:
        png = pixels_only(png) if png is not None else None  # once per image, not per request
        with self.cond:
            self.version, self.error, self.line, self.clock = version, error, line, clock
            if png is not None:
                self.png = png  # on an error the last good image stays
            self.cond.notify_all()

    def message(self) -> str:
        return json.dumps(
            {"version": self.version, "error": self.error, "line": self.line, "clock": self.clock}
        )

    def close(self) -> None:
        with self.cond:
            self.closed = True
            self.cond.notify_all()


def _static(name: str) -> bytes:
    return (resources.files("lighthouse.live") / "static" / name).read_bytes()


class Handler(BaseHTTPRequestHandler):
    state: LiveState  # set on the class made per server
    server_version = "lighthouse"
    timeout = CLIENT_TIMEOUT_S  # set on the socket before the request is read: reads and writes

    def log_message(self, fmt, *args) -> None:  # quiet: the watcher prints its own lines
        log.debug("live page %s: " + fmt, self.client_address[1], *args)

    def setup(self) -> None:
        super().setup()
        self.rfile.close()  # the socket's own reader, replaced by one that keeps the deadline
        self.reader = DeadlineReader(self.connection, CLIENT_TIMEOUT_S)
        self.rfile = io.BufferedReader(self.reader)

    def handle_one_request(self) -> None:
        """One request under REQUEST_DEADLINE_S for all it reads. The base class discards a
        connection whose read timed out (logged at debug level); one cut at the deadline is
        told so first, without waiting on a client that may not read."""
        self.reader.start(REQUEST_DEADLINE_S)
        try:
            super().handle_one_request()
        finally:
            self.reader.stop()
        if self.reader.expired:
            body = f"the request was not complete within {REQUEST_DEADLINE_S:g} s\n"
            _send_now(self.connection, 408, "Request Timeout", body)

    def _send(self, code: int, body: bytes, ctype: str, extra: dict | None = None) -> None:
        self.send_response(code)
        self.send_header("Content-Type", ctype)
        self.send_header("Content-Length", str(len(body)))
        self.send_header("Cache-Control", "no-store")
        self.send_header("X-Content-Type-Options", "nosniff")
        for k, v in (extra or {}).items():
            self.send_header(k, v)
        self.end_headers()
        self.wfile.write(body)

    def _host_ok(self) -> bool:
        """Whether the request names this server as the page did: a loopback name and our port."""
        hosts = self.headers.get_all("Host") or []
        port = self.server.server_address[1]
        names = {f"{h}:{port}" for h in HOSTS} | (set(HOSTS) if port == 80 else set())  # 80: no port
        return len(hosts) == 1 and hosts[0].strip().lower() in names

    def _refuse_host(self) -> bool:
        if self._host_ok():
            return False
        port = self.server.server_address[1]
        body = f"misdirected request: this server answers to 127.0.0.1:{port} and localhost:{port}\n"
        self._send(421, body.encode(), "text/plain; charset=utf-8")
        return True

    def do_POST(self) -> None:
        """``/control``: the page's play, pause or scrub. Only JSON (a cross-site form or beacon
        cannot send it without a preflight, which is never answered) from this server's own page
        (an Origin, where the browser sends one, naming it)."""
        if self._refuse_host():
            return
        text = "text/plain; charset=utf-8"
        if self.path.split("?", 1)[0] != "/control":
            self._send(404, b"not found\n", text)
            return
        port = self.server.server_address[1]
        origin = self.headers.get("Origin")
        if origin is not None and origin.lower() not in {f"http://{h}:{port}" for h in HOSTS}:
            self._send(403, b"controls are taken from this server's own page only\n", text)
            return
        if (self.headers.get("Content-Type") or "").split(";")[0].strip().lower() != "application/json":
            self._send(415, b"expected application/json\n", text)
            return
        try:
            length = int(self.headers.get("Content-Length") or "")
        except ValueError:
            self._send(411, b"a Content-Length is required\n", text)
            return
        if not 0 < length <= MAX_CONTROL_BYTES:
            self._send(413, f"a control is at most {MAX_CONTROL_BYTES} bytes\n".encode(), text)
            return
        try:
            play, seek = parse_control(json.loads(self.rfile.read(length)))
        except (ValueError, UnicodeDecodeError) as exc:
            self._send(400, f"{exc}\n".encode(), text)
            return
        self.state.controls.ask(play, seek)
        self._send(204, b"", text)

    def do_GET(self) -> None:
        if self._refuse_host():
            return
        path = self.path.split("?", 1)[0]
        if path in STATIC:
            name, ctype = STATIC[path]
            # No other site may frame the page (nor click through it).
            self._send(200, _static(name), ctype, {"Content-Security-Policy": "frame-ancestors 'none'"})
        elif path == "/image.png":
            with self.state.cond:
                png = self.state.png
            if png is None:
                self._send(404, b"no image yet\n", "text/plain")
            else:
                self._send(200, png, "image/png")
        elif path == "/events":
            if not self.server.event_slots.acquire(blocking=False):
                body = f"too many live pages open ({MAX_EVENT_CLIENTS} at most): close one and reload\n"
                self._send(503, body.encode(), "text/plain; charset=utf-8", {"Retry-After": "5"})
                return
            try:
                self._events()
            finally:
                self.server.event_slots.release()
        else:
            self._send(404, b"not found\n", "text/plain")

    def _events(self) -> None:
        self.send_response(200)
        self.send_header("Content-Type", "text/event-stream")
        self.send_header("Cache-Control", "no-store")
        self.end_headers()
        seen = -1
        while True:
            with self.state.cond:
                if self.state.version == seen and not self.state.closed:
                    self.state.cond.wait(timeout=KEEPALIVE_S)
                if self.state.closed:
                    return
                version, message = self.state.version, self.state.message()
            if version != seen:
                self.wfile.write(f"data: {message}\n\n".encode())
                seen = version
            else:
                self.wfile.write(b": keep-alive\n\n")
            self.wfile.flush()


class LiveServer(ThreadingHTTPServer):
    """The threading server with its limits: a larger backlog, a bounded number of connections
    (in all and from each address) and event streams, an accept loop that pauses when out of file
    descriptors, and clients that go away logged at debug level instead of printed as tracebacks."""

    request_queue_size = BACKLOG
    daemon_threads = True

    def __init__(self, address, handler) -> None:
        self.connections = ConnectionSlots(MAX_CONNECTIONS, MAX_CONNECTIONS_PER_ADDRESS)
        self.event_slots = threading.BoundedSemaphore(MAX_EVENT_CLIENTS)
        self._pause = 0.0
        super().__init__(address, handler)

    def get_request(self):
        try:
            request = super().get_request()
        except OSError as exc:
            # The listening socket stays readable while the connection waits in the backlog: without
            # a pause the serve loop would retry at once, forever, at full CPU.
            if exc.errno in (errno.EMFILE, errno.ENFILE, errno.ENOBUFS, errno.ENOMEM):
                self._pause = min(max(self._pause * 2, ACCEPT_BACKOFF_S[0]), ACCEPT_BACKOFF_S[1])
                log.debug("live page: accept: %s; pausing %.2f s", exc.strerror, self._pause)
                time.sleep(self._pause)
            raise
        self._pause = 0.0
        return request

    def process_request(self, request, client_address) -> None:
        refused = self.connections.take(client_address[0])
        if refused is not None:
            _send_now(request, 503, "Service Unavailable", refused + "\n", {"Retry-After": "5"})
            self.shutdown_request(request)
            return
        try:
            super().process_request(request, client_address)
        except BaseException:
            self.connections.give(client_address[0])  # no thread started to give it back
            raise

    def process_request_thread(self, request, client_address) -> None:
        try:
            super().process_request_thread(request, client_address)
        finally:
            self.connections.give(client_address[0])

    def handle_error(self, request, client_address) -> None:
        exc = sys.exc_info()[1]
        if isinstance(exc, OSError):  # reset, broken pipe, timed out: the client went away
            log.debug("live page client %s went away: %s", client_address[1], exc)
        else:  # a fault of ours: one line, not the request's traceback in the watch terminal
            log.error("live page: %s: %s", type(exc).__name__, exc)


def _send_now(sock: socket.socket, code: int, reason: str, body: str, extra: dict | None = None) -> None:
    """A short response written without waiting (neither the accept loop nor a thread dropping a
    slow client may block on it): what the socket's buffer takes, then the connection closes.
    What the client sent and nobody read is discarded first: closing over unread input makes the
    kernel reset the connection, and the client may lose the response."""
    data = body.encode()
    head = f"HTTP/1.0 {code} {reason}\r\nContent-Type: text/plain; charset=utf-8\r\n"
    head += "".join(f"{k}: {v}\r\n" for k, v in (extra or {}).items())
    head += f"Content-Length: {len(data)}\r\nConnection: close\r\n\r\n"
    try:
        sock.setblocking(False)
        with contextlib.suppress(BlockingIOError):
            sock.recv(65536)
        sock.send(head.encode() + data)
    except OSError:
        pass


def serve(state: LiveState, port: int) -> ThreadingHTTPServer:
    """Start the server on 127.0.0.1:port (0: a free port) in a daemon thread."""
    handler = type("LiveHandler", (Handler,), {"state": state})
    try:
        server = LiveServer(("127.0.0.1", port), handler)
    except OSError as exc:
        raise SceneError(
            f"--serve {port}: cannot listen on 127.0.0.1:{port} ({exc.strerror}); --serve 0 picks a free port"
        ) from None
    threading.Thread(target=server.serve_forever, name="lighthouse-serve", daemon=True).start()
    return server
