"""Images compressed and written in a background thread while the next one renders (issue #12).

zlib releases the GIL while it compresses, so on two cores the PNG of image N is made while the
GPU (llvmpipe's threads) and Python work on image N+1. At most ``depth`` images wait to be written
(the queue is bounded: memory stays bounded whatever the batch), and ``submit`` blocks when it is
full. Each write is atomic (lighthouse/output/atomic.py). Results come back to the caller's thread
in submission order (``finished``), so what is printed and which errors are reported follow the
batch's order, and the error boundary stays in one thread.

On an exception in the caller (a signal included), ``close(cancel=True)`` drops what has not
started, lets the write under way finish (it is atomic: a whole file or none, never a temporary
left: signals reach the main thread only), and joins the thread.
"""

from __future__ import annotations

import queue
import threading
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

from lighthouse.signals import held

POLL = 0.05  # seconds a blocking wait lasts before a held signal may be raised (see _wait_done)
DEPTH = 2  # images waiting beside the one being written: enough to overlap, measured in the bench
TRIM_EVERY = 16  # images between returns of freed heap memory to the system (glibc's malloc_trim)


def _malloc_trim():
    """glibc's malloc_trim, or None elsewhere. Freed images and compression buffers stay in the
    process's heap otherwise: a batch's peak memory crept up 3 MB a hundred scenes (146 MB at 10,
    153 at 300) with the Python heap flat; trimmed every 16 images, 143 and 146 MB."""
    import ctypes
    import ctypes.util

    try:
        name = ctypes.util.find_library("c")
        trim = ctypes.CDLL(name).malloc_trim if name else None
    except (OSError, AttributeError):
        return None
    if trim is not None:
        trim.argtypes, trim.restype = [ctypes.c_size_t], ctypes.c_int
    return trim


@dataclass
class Done:
    key: Any  # what the caller gave with the job
    value: Any = None  # the job's return value
    error: BaseException | None = None


class ImageWriter:
    def __init__(self, depth: int = DEPTH) -> None:
        self.depth = depth
        self._jobs: queue.Queue = queue.Queue(maxsize=depth)
        self._done: queue.Queue = queue.Queue()
        self._thread: threading.Thread | None = None
        self._cancelled = threading.Event()
        self.in_flight = 0  # submitted and not yet taken back by finished()
        self._since_trim = 0
        self._trim = _malloc_trim()
        self.most_in_flight = 0  # the largest in_flight seen (the bounded-queue test reads it)

    def _run(self) -> None:
        while True:
            item = self._jobs.get()
            if item is None:
                return
            key, job = item
            if self._cancelled.is_set():
                continue  # dropped: never started
            try:
                self._done.put(Done(key, job()))
            except BaseException as exc:
                self._done.put(Done(key, error=exc))

    def submit(self, key: Any, job: Callable[[], Any]) -> None:
        """Queue ``job`` (blocks while ``depth`` jobs wait)."""
        if self._thread is None:
            self._thread = threading.Thread(target=self._run, name="lighthouse-writer")
            self._thread.start()
        while True:  # a signal is raised between waits, never inside the queue's lock
            with held():
                try:
                    self._jobs.put((key, job), timeout=POLL)
                except queue.Full:
                    continue
                self.in_flight += 1  # with the put: a signal never falls between them
                break
        self.most_in_flight = max(self.most_in_flight, self.in_flight)

    def finished(self, wait: bool = False) -> list[Done]:
        """The jobs done since the last call, in submission order; ``wait``: all submitted ones."""
        out = []
        while self.in_flight:
            try:
                done = self._done.get_nowait() if not wait else self._wait_done()
            except queue.Empty:
                break
            self.in_flight -= 1
            out.append(done)
        self._since_trim += len(out)
        if self._trim is not None and self._since_trim >= TRIM_EVERY:
            self._since_trim = 0
            self._trim(0)
        return out

    def _wait_done(self) -> Done:
        """The next job done, a signal raised only between waits (held(): raised inside the queue's
        lock, it could leave the lock held, and the writer thread's put would wait for ever)."""
        while True:
            with held():
                try:
                    return self._done.get(timeout=POLL)
                except queue.Empty:
                    continue

    def close(self, cancel: bool = False) -> list[Done]:
        """Stop the thread after the queued jobs (``cancel``: after the one under way); returns
        the jobs finished and not yet taken back."""
        if cancel:
            self._cancelled.set()
        if self._thread is not None:
            self._jobs.put(None)
            while self._thread.is_alive():  # joined in short waits, for the same reason
                with held():
                    self._thread.join(POLL)
            self._thread = None
        out = []
        while not self._done.empty():
            out.append(self._done.get())
        self.in_flight = 0
        return out
