"""Drive ``lighthouse watch`` for real: a subprocess on a temporary copy of a scene and shaders,
its output lines collected in the order it printed them, and waits on those lines (never sleeps).

Every wait is bounded by TIMEOUT, which only a real failure reaches: the tests wait for the
watcher's own signal lines ("serving", "watching", a render's "-> out.png", an error), never for
a fixed time."""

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
TIMEOUT = 120.0  # seconds any one wait may take: far above a loaded 2-core machine's worst case
_EOF = None  # what the pump queues when the watcher's output ends
# ``python -m lighthouse``, with Ctrl-C's handler in place whatever the test run inherited: a
# process started with SIGINT ignored (a suite run in the background of a script, under nohup)
# passes that on, and its watchers would then ignore the SIGINT that stops them.
LAUNCH = (
    "import runpy, signal; signal.signal(signal.SIGINT, signal.default_int_handler); "
    "runpy.run_module('lighthouse', run_name='__main__', alter_sys=True)"
)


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
        self.lines: queue.Queue[str | None] = queue.Queue()
        self.seen: list[str] = []
        env = dict(
            os.environ, PYTHONUNBUFFERED="1", PYTHONPATH=str(Path(__file__).parents[2])
        )  # this checkout
        # One pipe for stdout and stderr: the lines arrive in the order the watcher printed them
        # ("serving" and "watching" go to stderr, renders to stdout; two pipes read by two threads
        # could swap them, and a wait would then skip the line it waits for).
        self.proc = subprocess.Popen(
            [
                sys.executable,
                "-c",
                LAUNCH,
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
            stderr=subprocess.STDOUT,
            text=True,
            env=env,
        )
        threading.Thread(target=self._pump, args=(self.proc.stdout,), daemon=True).start()

    def _pump(self, stream) -> None:
        for line in stream:
            self.lines.put(line.rstrip("\n"))
        self.lines.put(_EOF)

    def wait_line(self, predicate, timeout: float = TIMEOUT) -> str:
        """The next output line (from now on) that satisfies ``predicate``."""
        deadline = time.monotonic() + timeout
        while True:
            try:
                line = self.lines.get(timeout=max(0.0, deadline - time.monotonic()))
            except queue.Empty:
                raise AssertionError(f"no such line within {timeout:.0f} s; output: {self.seen}") from None
            if line is _EOF:
                self.lines.put(_EOF)  # later waits fail the same way
                raise AssertionError(f"watch exited ({self.proc.wait()}); output: {self.seen}")
            self.seen.append(line)
            if predicate(line):
                return line

    def watching(self) -> None:
        """Wait until the watcher runs: edits before it are not guaranteed to be seen."""
        self.wait_line(lambda s: s.startswith("watching"))

    def rendered(self, changed: str | None = None) -> str:
        """The next render's line (of a change to the file named ``changed``, if given: the tests
        watch the repository's glsl/ too, where a shader saved meanwhile makes a render of its
        own); out.png is complete then (the line follows the write)."""

        def wanted(line: str) -> bool:
            if "-> out.png" not in line:
                return False
            names = line.split(" changed: ", 1)[0].split(", ") if " changed: " in line else []
            return changed is None or any(n == changed or n.endswith("/" + changed) for n in names)

        return self.wait_line(wanted)

    def write(self, path: Path, text: str) -> None:
        """Save as most editors do: a temporary file in the same folder renamed over the old one,
        so that the watcher sees one change and never a half-written file. (An in-place write is
        a truncation and a write, two changes that a loaded machine can show apart: first an
        empty file, then another render of the same contents, racing a test that reads out.png.)"""
        tmp = path.with_name(f".{path.name}.tmp")  # not a .glsl name: the watcher ignores it
        tmp.write_text(text)
        os.replace(tmp, path)

    def edit(self, path: Path, old: str, new: str, in_place: bool = False) -> None:
        text = path.read_text()
        assert old in text, old
        if in_place:
            path.write_text(text.replace(old, new))
        else:
            self.write(path, text.replace(old, new))

    def __enter__(self) -> Watcher:
        return self

    def __exit__(self, *exc) -> None:
        if self.proc.poll() is None:  # a failed test: leave no watcher behind
            self.proc.kill()
            self.proc.wait()

    def stop(self) -> int:
        if self.proc.poll() is None:
            self.proc.send_signal(signal.SIGINT)
            try:
                return self.proc.wait(timeout=TIMEOUT)
            except subprocess.TimeoutExpired:
                self.proc.kill()
                raise
        return self.proc.returncode
