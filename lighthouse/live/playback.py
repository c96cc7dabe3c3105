"""An animated scene played in the live page (watch --serve): the clock the page controls (play,
pause, scrub) and advances in real time, looping over the scene's duration. The page's requests
only set what the clock should do; the render thread reads them between renders (GL work stays
on that thread)."""

from __future__ import annotations

import math
import threading
from collections.abc import Callable
from dataclasses import dataclass, field
from time import monotonic


@dataclass
class Controls:
    """What the page asked for since the render thread last looked (the HTTP threads write it)."""

    lock: threading.Lock = field(default_factory=threading.Lock)
    play: bool | None = None
    seek: float | None = None

    def ask(self, play: bool | None = None, seek: float | None = None) -> None:
        with self.lock:
            if play is not None:
                self.play = play
            if seek is not None:
                self.seek = seek

    def take(self) -> tuple[bool | None, float | None]:
        with self.lock:
            asked = self.play, self.seek
            self.play = self.seek = None
        return asked


def parse_control(body: object) -> tuple[bool | None, float | None]:
    """The page's request, ``{"play": true}`` or ``{"seek": 1.5}`` (both may be given), or ValueError."""
    if not isinstance(body, dict) or not body or set(body) - {"play", "seek"}:
        raise ValueError('expected {"play": true|false} or {"seek": seconds}')
    play, seek = body.get("play"), body.get("seek")
    if play is not None and not isinstance(play, bool):
        raise ValueError("play: expected true or false")
    if seek is not None:
        if (
            isinstance(seek, bool)
            or not isinstance(seek, (int, float))
            or not math.isfinite(seek)
            or seek < 0
        ):
            raise ValueError("seek: expected seconds, a finite number >= 0")
        seek = float(seek)
    return play, seek


@dataclass
class Clock:
    """The time shown: paused at ``time``, or playing from it at wall-clock speed, looping over
    ``duration`` (None: no end)."""

    fps: float
    duration: float | None
    time: float = 0.0
    playing: bool = False
    now: Callable[[], float] = monotonic
    _since: float | None = None

    def apply(self, play: bool | None, seek: float | None) -> bool:
        """The page's request; whether what the page shows changes (the frame, or play and pause)."""
        changed = False
        if seek is not None:
            self.time, changed = self._wrap(seek), True
            self._since = self.now()
        if play is not None and play != self.playing:
            self.playing, self._since, changed = play, self.now(), True
        return changed

    def advance(self) -> bool:
        """Move a playing clock to now; whether it moved by a frame or more."""
        if not self.playing:
            return False
        now = self.now()
        step = now - (self._since if self._since is not None else now)
        if step < 1 / self.fps:
            return False
        self.time, self._since = self._wrap(self.time + step), now
        return True

    def _wrap(self, t: float) -> float:
        return t % self.duration if self.duration else t

    @property
    def frame(self) -> int:
        return math.floor(self.time * self.fps + 1e-9)

    def message(self) -> dict:
        return {
            "time": self.time,
            "frame": self.frame,
            "fps": self.fps,
            "duration": self.duration,
            "playing": self.playing,
        }
