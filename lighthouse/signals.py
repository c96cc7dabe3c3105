"""SIGTERM and SIGINT as exceptions, so that a stopped run unwinds through every cleanup (GPU
objects released, temporary files removed), and held off while a file is written, so that a
signal never leaves a temporary or a partial file: the write finishes, then the signal is raised.

A second signal during a held write is raised at once (a hung write can still be stopped); the
write's own cleanup then removes its temporary file. Signals reach Python in the main thread
only, so only the main thread's writes are held.
"""

from __future__ import annotations

import signal
import threading
from contextlib import contextmanager


class Terminated(BaseException):
    """SIGTERM, raised as SIGINT raises KeyboardInterrupt: not an Exception, so no handler of
    errors catches it on the way up."""


SIGNALS = (signal.SIGINT, signal.SIGTERM)
_held = 0  # depth of held() blocks in the main thread
_pending: int | None = None  # a signal that arrived while held


def exception(signum: int) -> BaseException:
    return KeyboardInterrupt() if signum == signal.SIGINT else Terminated()


def _handler(signum: int, frame) -> None:
    global _pending
    if _held and _pending is None:
        _pending = signum
        return
    _pending = None  # a second signal is raised now, in place of the held one
    raise exception(signum)


def _in_main_thread() -> bool:
    return threading.current_thread() is threading.main_thread()


@contextmanager
def raised():
    """SIGINT and SIGTERM raise (and are held by held()) inside the block; the previous handlers
    are back after it (commands also run in-process, under tests). An ignored signal stays ignored."""
    if not _in_main_thread():
        yield
        return
    previous = {s: signal.getsignal(s) for s in SIGNALS}
    for s, old in previous.items():
        if old is not signal.SIG_IGN:
            signal.signal(s, _handler)
    try:
        yield
    finally:
        for s, old in previous.items():
            if old is not None:  # None: a handler not set from Python, which cannot be put back
                signal.signal(s, old)


def result_of(future, poll: float = 0.05):
    """``future.result()``, with a signal raised only between waits, never inside one: raised inside
    Future.result's condition it could leave the future's lock held, and the executor's shutdown
    (which cancels the futures, taking each lock) then waited for ever (seen in CI, a SIGTERM to
    render --jobs 2). A signal waits at most ``poll`` seconds."""
    from concurrent.futures import wait

    while True:
        with held():
            done, _ = wait([future], timeout=poll)
        if done:
            return future.result()


@contextmanager
def held():
    """Hold SIGINT and SIGTERM off for the block; one that arrived is raised when the block ends."""
    global _held, _pending
    if not _in_main_thread():
        yield
        return
    _held += 1
    try:
        yield
    finally:
        _held -= 1
        if not _held and _pending is not None:
            signum, _pending = _pending, None
            raise exception(signum)
