"""The live page: a small HTTP server on 127.0.0.1 serving one page, its script, the current image
and a server-sent event stream; nothing else of the disk is reachable (exact paths only)."""

from __future__ import annotations

import json
import threading
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer
from importlib import resources

from lighthouse.errors import SceneError

STATIC = {
    "/": ("index.html", "text/html; charset=utf-8"),
    "/app.js": ("app.js", "text/javascript; charset=utf-8"),
}


class LiveState:
    """What the page shows, shared with the render thread under a condition variable."""

    def __init__(self) -> None:
        self.cond = threading.Condition()
        self.version = 0
        self.png: bytes | None = None
        self.error: str | None = None
        self.line = ""
        self.closed = False

    def publish(self, version: int, png: bytes | None, error: str | None, line: str) -> None:
        with self.cond:
            self.version, self.error, self.line = version, error, line
            if png is not None:
                self.png = png  # on an error the last good image stays
            self.cond.notify_all()

    def message(self) -> str:
        return json.dumps({"version": self.version, "error": self.error, "line": self.line})

    def close(self) -> None:
        with self.cond:
            self.closed = True
            self.cond.notify_all()


def _static(name: str) -> bytes:
    return (resources.files("lighthouse.live") / "static" / name).read_bytes()


class Handler(BaseHTTPRequestHandler):
    state: LiveState  # set on the class made per server
    server_version = "lighthouse"

    def log_message(self, fmt, *args) -> None:  # quiet: the watcher prints its own lines
        pass

    def _send(self, code: int, body: bytes, ctype: str, extra: dict | None = None) -> None:
        self.send_response(code)
        self.send_header("Content-Type", ctype)
        self.send_header("Content-Length", str(len(body)))
        self.send_header("Cache-Control", "no-store")
        for k, v in (extra or {}).items():
            self.send_header(k, v)
        self.end_headers()
        self.wfile.write(body)

    def do_GET(self) -> None:
        path = self.path.split("?", 1)[0]
        if path in STATIC:
            name, ctype = STATIC[path]
            self._send(200, _static(name), ctype)
        elif path == "/image.png":
            with self.state.cond:
                png = self.state.png
            if png is None:
                self._send(404, b"no image yet\n", "text/plain")
            else:
                self._send(200, png, "image/png")
        elif path == "/events":
            self._events()
        else:
            self._send(404, b"not found\n", "text/plain")

    def _events(self) -> None:
        self.send_response(200)
        self.send_header("Content-Type", "text/event-stream")
        self.send_header("Cache-Control", "no-store")
        self.end_headers()
        seen = -1
        try:
            while True:
                with self.state.cond:
                    if self.state.version == seen and not self.state.closed:
                        self.state.cond.wait(timeout=10)
                    if self.state.closed:
                        return
                    version, message = self.state.version, self.state.message()
                if version != seen:
                    self.wfile.write(f"data: {message}\n\n".encode())
                    seen = version
                else:
                    self.wfile.write(b": keep-alive\n\n")
                self.wfile.flush()
        except (BrokenPipeError, ConnectionResetError):
            return


def serve(state: LiveState, port: int) -> ThreadingHTTPServer:
    """Start the server on 127.0.0.1:port (0: a free port) in a daemon thread."""
    handler = type("LiveHandler", (Handler,), {"state": state})
    try:
        server = ThreadingHTTPServer(("127.0.0.1", port), handler)
    except OSError as exc:
        raise SceneError(
            f"--serve {port}: cannot listen on 127.0.0.1:{port} ({exc.strerror}); --serve 0 picks a free port"
        ) from None
    server.daemon_threads = True
    threading.Thread(target=server.serve_forever, name="lighthouse-serve", daemon=True).start()
    return server
