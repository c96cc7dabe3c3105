"""A real Dask cluster on this machine, started with Dask's own command line as a deployment
would be (``dask scheduler``, ``dask worker``): for the tests of ``render --dask`` and the bench.

Workers run without a nanny, so a worker killed is gone (a nanny would restart it), and in their
own folder, so a scene's relative paths reach them only through the client's folder.
"""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

DASK = Path(sys.executable).with_name("dask")  # the venv's own console script


class LocalCluster:
    def __init__(self, folder: Path, workers: int = 2, config: dict[str, str] | None = None) -> None:
        """``config``: Dask settings for every process, as environment variables
        (``{"DASK_DISTRIBUTED__SCHEDULER__ALLOWED_FAILURES": "0"}``)."""
        self.env = {**os.environ, **(config or {})}
        self.folder = folder
        self.scheduler_file = folder / "scheduler.json"
        self.workers: dict[str, subprocess.Popen] = {}
        self._log = open(folder / "cluster.log", "wb")  # noqa: SIM115  (closed in close())
        self.scheduler = self._start(["scheduler", "--host", "127.0.0.1", "--port", "0", "--no-dashboard"])
        # The scheduler writes its file in place: it can exist and still be empty or half-written
        # (a fresh-clone run read it empty), so wait for its address, not for the file.
        _wait(lambda: self._address() is not None, "the scheduler's file", self.scheduler)
        self.address = self._address()
        for k in range(workers):
            self.add_worker(f"w{k}")
        self.wait_for(workers)

    def _address(self) -> str | None:
        try:
            return json.loads(self.scheduler_file.read_text())["address"]
        except (OSError, ValueError, KeyError):
            return None

    def _start(self, args: list[str]) -> subprocess.Popen:
        return subprocess.Popen(
            [str(DASK), *args, "--scheduler-file", str(self.scheduler_file)],
            cwd=self.folder,
            env=self.env,
            stdout=self._log,
            stderr=subprocess.STDOUT,
        )

    def add_worker(self, name: str) -> None:
        self.workers[name] = self._start(
            ["worker", "--nthreads", "1", "--no-nanny", "--no-dashboard", "--name", name]
        )

    def client(self):
        from distributed import Client

        return Client(scheduler_file=str(self.scheduler_file), timeout="20s", set_as_default=False)

    def wait_for(self, n: int) -> None:
        with self.client() as client:
            client.wait_for_workers(n, timeout=60)

    def kill(self, name: str) -> None:
        """The worker killed as a node lost is: no goodbye to the scheduler."""
        self.workers[name].send_signal(signal.SIGKILL)
        self.workers[name].wait()

    def close(self) -> None:
        for p in [*self.workers.values(), self.scheduler]:
            if p.poll() is None:
                p.terminate()
        for p in [*self.workers.values(), self.scheduler]:
            try:
                p.wait(timeout=20)
            except subprocess.TimeoutExpired:
                p.kill()
                p.wait()
        self._log.close()

    def __enter__(self) -> LocalCluster:
        return self

    def __exit__(self, *exc) -> None:
        self.close()


def _wait(ready, what: str, process: subprocess.Popen, timeout: float = 60) -> None:
    end = time.monotonic() + timeout
    while not ready():
        if process.poll() is not None or time.monotonic() > end:
            raise RuntimeError(f"{what} did not appear (exit status {process.poll()})")
        time.sleep(0.05)
