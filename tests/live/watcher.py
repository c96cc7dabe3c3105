"""Drive ``lighthouse watch`` for real: a subprocess on a temporary copy of a scene and shaders,
its output lines collected, and bounded waits (never sleeps as assertions)."""

from __future__ import annotations

import os
import queue
import shutil
import signal
import subprocess
import sys
import threading
import time
from pathlib import Path

ROOT = Path(__file__).parents[2]
TIMEOUT = 30.0  # seconds any one wait may take on a loaded 2-core machine


class Watcher:
    def __init__(self, tmp: Path, *extra: str, scene: str = "reference_sphere.yaml") -> None:
        self.dir = tmp
        (tmp / "glsl" / "lib").mkdir(parents=True)
        shutil.copy(ROOT / "glsl" / "lib" / "blinn_phong.glsl", tmp / "glsl" / "lib" / "blinn_phong.glsl")
        self.scene = tmp / "s.yaml"
        self.scene.write_text(
            (ROOT / "scenes" / scene).read_text().replace("size: [512, 512]", "size: [96, 96]")
        )
        self.out = tmp / "out.png"
        self.lines: queue.Queue[str] = queue.Queue()
        self.seen: list[str] = []
        env = dict(os.environ, PYTHONUNBUFFERED="1")
        self.proc = subprocess.Popen(
            [
                sys.executable,
                "-m",
                "lighthouse",
                "watch",
                "s.yaml",
                "-o",
                "out.png",
                "--glsl",
                "glsl",
                *extra,
            ],
            cwd=tmp,
            stdout=subprocess.PIPE,
            stderr=subprocess.PIPE,
            text=True,
            env=env,
        )
        for stream in (self.proc.stdout, self.proc.stderr):
            threading.Thread(target=self._pump, args=(stream,), daemon=True).start()

    def _pump(self, stream) -> None:
        for line in stream:
            self.lines.put(line.rstrip("\n"))

    def wait_line(self, predicate, timeout: float = TIMEOUT) -> str:
        """The next output line (from now on) that satisfies ``predicate``."""
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            try:
                line = self.lines.get(timeout=0.1)
            except queue.Empty:
                if self.proc.poll() is not None:
                    raise AssertionError(
                        f"watch exited ({self.proc.returncode}); output: {self.seen}"
                    ) from None
                continue
            self.seen.append(line)
            if predicate(line):
                return line
        raise AssertionError(f"no such line within {timeout} s; output: {self.seen}")

    def watching(self) -> None:
        """Wait until the watcher runs: edits before it are not guaranteed to be seen."""
        self.wait_line(lambda s: s.startswith("watching"))

    def rendered(self) -> str:
        return self.wait_line(lambda s: "-> out.png" in s)

    def edit(self, path: Path, old: str, new: str) -> None:
        text = path.read_text()
        assert old in text, old
        path.write_text(text.replace(old, new))

    def stop(self) -> int:
        if self.proc.poll() is None:
            self.proc.send_signal(signal.SIGINT)
            try:
                return self.proc.wait(timeout=TIMEOUT)
            except subprocess.TimeoutExpired:
                self.proc.kill()
                raise
        return self.proc.returncode
