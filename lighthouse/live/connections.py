"""What the live page's server bounds per connection and per client address (issue #22).

A socket timeout bounds each read, not a request: a client sending one header byte every few
seconds would hold its connection (and its thread) for as long as it likes. ``DeadlineReader``
puts one deadline on everything a request reads (its line, its headers, a ``/control`` body),
each read waiting at most the idle timeout and never past the deadline. ``ConnectionSlots``
counts the connections open in all and from each address, so that one client cannot take every
slot (all of 127.0.0.0/8 is loopback: a local process can connect from many addresses)."""

from __future__ import annotations

import io
import socket
import threading
import time
from collections import Counter


class DeadlineReader(io.RawIOBase):
    """The socket's reads, each bounded by ``idle_s`` and, while a request is being read, all of
    them by its deadline. Wrapped in an ``io.BufferedReader`` as the handler's ``rfile``; writes go
    to the socket directly, under ``idle_s`` (restored after every read)."""

    def __init__(self, sock: socket.socket, idle_s: float) -> None:
        super().__init__()
        self.sock, self.idle_s = sock, idle_s
        self.deadline: float | None = None
        self.expired = False  # the last request was cut at its deadline

    def start(self, seconds: float) -> None:
        """A request begins: everything it reads must arrive within ``seconds`` from now."""
        self.deadline, self.expired = time.monotonic() + seconds, False

    def stop(self) -> None:
        self.deadline = None

    def readable(self) -> bool:
        return True

    def readinto(self, buffer) -> int:
        wait = self.idle_s
        if self.deadline is not None:
            left = self.deadline - time.monotonic()
            if left <= 0:
                self.expired = True
                raise TimeoutError("the request was not complete by its deadline")
            wait = min(wait, left)
        self.sock.settimeout(wait)
        try:
            return self.sock.recv_into(buffer)
        except TimeoutError:
            self.expired = self.deadline is not None and time.monotonic() >= self.deadline
            raise
        finally:
            self.sock.settimeout(self.idle_s)


class ConnectionSlots:
    """Connections open at once: at most ``total``, and at most ``per_address`` from one address.
    ``take`` is called by the accept loop, ``give`` by the connection's thread when it ends."""

    def __init__(self, total: int, per_address: int) -> None:
        self.total, self.per_address = total, per_address
        self._lock = threading.Lock()
        self._open = 0
        self._by_address: Counter[str] = Counter()

    def take(self, address: str) -> str | None:
        """None if a slot was taken for ``address``, else why not (the 503's text)."""
        with self._lock:
            if self._by_address[address] >= self.per_address:
                return f"too many connections from {address} ({self.per_address} at most)"
            if self._open >= self.total:
                return f"too many connections ({self.total} at most)"
            self._open += 1
            self._by_address[address] += 1
            return None

    def give(self, address: str) -> None:
        with self._lock:
            self._open -= 1
            self._by_address[address] -= 1
            if not self._by_address[address]:
                del self._by_address[address]  # the table holds open addresses only

    def counts(self) -> tuple[int, int]:
        """(connections open, addresses with one open): what a test can check frees again."""
        with self._lock:
            return self._open, len(self._by_address)
