"""A batch on a Dask cluster (``render --dask ADDRESS``): each scene one task, run by a worker that
holds one warm Renderer, its result sent back as the Outcome a worker process sends (batch.py).

Where the images are written, and why: **by the workers**, at the paths the command line names,
which the workers see through a shared filesystem mounted at the same path (the client's folder: a
cluster's home or scratch, as dask-jobqueue on Slurm or PBS has it). The workers read the scenes,
meshes and textures there anyway, an image then crosses the network once (not worker -> client ->
disk), and the client's memory and bandwidth do not bound the batch; what comes back is a few
hundred bytes a scene. Each image is written atomically (a temporary file renamed), so a worker
killed mid-write leaves nothing half-written, and the scheduler reruns its scenes elsewhere.

Each worker runs lighthouse's work on one thread of its own (``SessionPlugin``): a GL context is
current in one thread only, and a scene's paths are relative to the client's folder, which that
thread enters before each scene. A worker thus renders one scene at a time, whatever its
``--nthreads`` (llvmpipe already uses every core for one draw; a GPU has one context): start one
worker process per context (``dask worker --nworkers N --nthreads 1``).
"""

from __future__ import annotations

import os
import re
from collections import deque
from collections.abc import Callable
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

from lighthouse import DISTRIBUTION
from lighthouse.errors import RenderError, SceneError
from lighthouse.jobs.batch import Outcome, work
from lighthouse.scene.access import env_roots

try:
    from distributed import WorkerPlugin
except ImportError:  # the extra is not installed: client_for says so before anything uses this
    WorkerPlugin = object

EXTRA = f"pip install '{DISTRIBUTION}[dask]'"
PLUGIN = "lighthouse-session"
CHUNK_MAX = 16
RETRIED = "the Dask workers rendering it with other scenes died; rendered again alone"
# tcp://host:port or host:port, the host a name, IPv4 or [IPv6]. (tls:// needs Dask's security
# settings, which this command does not take.)
_ADDRESS = re.compile(r"(?:tcp://)?(?:\[[0-9a-fA-F:.]+\]|[A-Za-z0-9_.-]+):\d{1,5}")


def client_for(address: str):
    """A Dask client of the scheduler at ``address`` (tcp://host:port, host:port, or a scheduler
    file's path, as ``dask scheduler --scheduler-file`` and dask-jobqueue write); a one-line error
    where the extra is missing or the scheduler does not answer."""
    try:
        import dask
        from distributed import Client
    except ImportError as exc:  # either: the extra installs both
        raise SceneError(f"--dask {address}: the Dask extra is not installed ({EXTRA})") from exc

    # Dask's own setting (DASK_DISTRIBUTED__COMM__TIMEOUTS__CONNECT, default 30s), as every Dask
    # tool waits for a scheduler.
    timeout = dask.config.get("distributed.comm.timeouts.connect")
    if Path(address).is_file():
        where = {"scheduler_file": address}
    elif _ADDRESS.fullmatch(address):
        where = {"address": address}
    else:  # checked here: a Client given a bad address hangs a minute at exit closing itself
        raise SceneError(
            f"--dask {address}: neither a scheduler address (tcp://host:port) nor a scheduler file"
        )
    try:
        return Client(**where, timeout=timeout, set_as_default=False)
    except OSError as exc:  # refused, timed out (an OSError)
        raise SceneError(f"--dask {address}: no Dask scheduler answered within {timeout} ({exc})") from exc


class SessionPlugin(WorkerPlugin):
    """One Renderer a worker, made and used on one thread of its own (see the module's docstring).

    ``idempotent``: registered again by a later batch with the same settings (its name says
    them), the running plugin stays, and with it the warm context and compiled programs."""

    idempotent = True

    def __init__(self, backend: str | None, search) -> None:
        self.backend, self.search = backend, search
        self.thread: ThreadPoolExecutor | None = None
        self.session = None

    def setup(self, worker) -> None:
        self.thread = ThreadPoolExecutor(1, thread_name_prefix="lighthouse")
        self.thread.submit(self._start)  # the context made before the first scene arrives

    def _start(self) -> None:
        from lighthouse.frame import Renderer

        if self.session is None:
            self.session = Renderer(self.backend, self.search)

    def run(self, tasks: list[tuple], cwd: str, allow: tuple[str, ...] = ()) -> list[Outcome]:
        return [self.thread.submit(self._run, task, cwd, allow).result() for task in tasks]

    def _run(self, task: tuple, cwd: str, allow: tuple[str, ...] = ()) -> Outcome:
        self._start()
        # The client's --allow-read folders, for its scenes alone (the plugin outlives batches); the
        # worker's own LIGHTHOUSE_ALLOW_READ adds to them (lighthouse/scene/access.py).
        self.session.resources.allow = tuple(Path(p) for p in allow)
        try:
            os.chdir(cwd)  # the scene's relative paths, as the client's command line gave them
        except OSError as exc:
            return Outcome(
                task[0],
                error=f"{task[1]}: this worker cannot enter {cwd} ({exc.strerror}): a Dask batch needs "
                "the client's folder shared with the workers at the same path",
                exit_code=1,
            )
        return work(self.session, task)

    def teardown(self, worker) -> None:
        if self.thread is not None:
            if self.session is not None:
                self.thread.submit(self.session.close).result()  # released on its own thread
            self.thread.shutdown(wait=True)


def render_on_worker(name: str, tasks: list[tuple], cwd: str, allow: tuple[str, ...] = ()) -> list[Outcome]:
    """The task a few scenes are: run by this worker's SessionPlugin (``name``)."""
    from distributed import get_worker

    return get_worker().plugins[name].run(tasks, cwd, allow)


def chunk_size(scenes: int, workers: int) -> int:
    """Scenes a task: a Dask task costs about 10 ms here beyond its work (make bench), half a
    512x512 scene, so a long batch sends several scenes a task; at least 8 tasks a worker keep
    the workers' shares even at the batch's end, and a worker lost loses at most CHUNK_MAX."""
    return max(1, min(CHUNK_MAX, scenes // (8 * max(1, workers))))


def plugin_name(backend: str | None, search) -> str:
    """One plugin (one Renderer) a worker for each backend and GLSL search path."""
    import hashlib

    return f"{PLUGIN}-{hashlib.sha1(repr((backend, search)).encode()).hexdigest()[:12]}"


def run_on_cluster(
    client,
    tasks: list[tuple],
    backend: str | None,
    search,
    emit: Callable[[Outcome], None],
    traceback: bool = False,
    allow: tuple = (),
) -> None:
    """``tasks`` (as batch.run_in_workers takes them) on ``client``'s cluster; ``emit`` gets the
    outcomes in the tasks' order. A few tasks per worker are submitted at a time, so that the
    client holds a bounded number of futures whatever the batch's length. A worker that dies takes
    its scenes with it and the scheduler reruns them on another; a scene that killed workers
    ``distributed.scheduler.allowed-failures`` times is reported as that scene's failure. On an
    exception here (a signal) what has not finished is cancelled (an image a worker is writing
    still completes: it is atomic) and the finished ones are emitted, then it propagates."""
    name = plugin_name(backend, search)
    client.register_plugin(SessionPlugin(backend, search), name=name)
    workers = max(1, len(client.scheduler_info(n_workers=-1).get("workers", {})))
    window = max(4, 2 * workers)  # tasks in flight: enough queued that no worker waits
    size = chunk_size(len(tasks), workers)
    cwd = os.getcwd()
    # --allow-read and allow_read=: the folders these scenes may read, sent with each task
    allow = tuple(str(Path(p).resolve()) for p in (*allow, *env_roots()))
    numbered = [(index, *task, traceback) for index, task in enumerate(tasks)]
    chunks = iter([numbered[i : i + size] for i in range(0, len(numbered), size)])
    pending: deque = deque()  # (its tasks, its future), in the batch's order
    retried: set[int] = set()  # scenes of a task whose workers died, sent again one by one

    def submit(chunk: list[tuple]) -> None:
        pending.append((chunk, client.submit(render_on_worker, name, chunk, cwd, allow, pure=False)))

    try:
        while True:
            while len(pending) < window and (chunk := next(chunks, None)) is not None:
                submit(chunk)
            if not pending:
                return
            chunk, future = pending[0]
            outcomes = _results(future, chunk)
            if outcomes is None:  # its worker kept dying: each scene again alone, to find which
                retried.update(task[0] for task in chunk)
                pending.popleft()
                for task in reversed(chunk):
                    pending.appendleft(
                        ([task], client.submit(render_on_worker, name, [task], cwd, allow, pure=False))
                    )
                continue
            pending.popleft()
            for outcome in outcomes:
                if outcome.index in retried:
                    outcome.warnings.insert(0, f"{tasks[outcome.index][0]}: {RETRIED}")
                emit(outcome)
    except BaseException:
        client.cancel([f for _, f in pending if not f.done()])
        for _, future in pending:
            if future.done() and future.status == "finished":
                for outcome in future.result():
                    emit(outcome)
        raise


def _results(future, chunk: list[tuple]) -> list[Outcome] | None:
    """The chunk's Outcomes. Where every worker that ran it died (KilledWorker): None for a chunk
    of several scenes (they are retried one by one), or that one scene's failure."""
    from distributed.scheduler import KilledWorker

    try:
        return future.result()
    except KilledWorker as exc:
        if len(chunk) > 1:
            return None
        index, scene_path = chunk[0][:2]
        error = RenderError(
            f"{scene_path}: every Dask worker that ran it died ({exc}); it was not rendered "
            "(distributed.scheduler.allowed-failures sets how many tries)"
        )
        return [Outcome(index, error=str(error), exit_code=error.exit_code)]
