"""A batch of scene files to images: one scene's render prepared as data (its warnings, its
explanation, the job that writes its image), and the same for N worker processes (issue #12).

``render`` runs ``prepare`` in its own process and hands each write to the background writer
(lighthouse/output/writer.py). With ``--jobs N`` each of N worker processes (spawned: a GL context
does not survive fork) holds its own Renderer (context, programs, caches), renders whole scenes and
writes their images, and sends back an ``Outcome``: what the parent prints, in the batch's order,
so the output is the same as one process's, byte for byte (tested). The parent keeps at most
``2 N`` scenes submitted (memory stays bounded), and on a signal cancels what has not started and
waits for what has: each image is written atomically, so none is left half-written.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

from lighthouse.errors import LighthouseError, RenderError, SceneError, internal_error, written_error
from lighthouse.output.targets import Target


@dataclass
class Prepared:
    warnings: list[str]
    explained: list[str]
    write: Callable[[], Path]  # writes the image (or, an output kept by --skip-existing, nothing); its path


def prepare(
    session,
    scene_path: Path,
    target: Target,
    overrides,
    explain: bool,
    strict: bool,
    skip_existing: bool = False,
) -> Prepared:
    """Load and render one scene; the image is written by the returned job. ``skip_existing``: an
    output that already holds the scene's hash (lighthouse/output/fingerprint.py) is kept."""
    return prepare_scene(session, session.load(scene_path, overrides), target, explain, strict, skip_existing)


def prepare_scene(session, scene, target: Target, explain: bool, strict: bool, skip_existing: bool = False):
    """``prepare`` of a scene already resolved (a frame of an animation: lighthouse/jobs/sequence.py)."""
    from lighthouse.output.fingerprint import KEY, scene_hash, written_hash
    from lighthouse.output.images import not_finite
    from lighthouse.output.scene_image import png_request, write_scene_output

    if strict and scene.advice:  # --strict: a warning about the files as written fails it
        raise SceneError(f"{scene.advice[0]} (--strict)")
    warnings = list(scene.warnings)
    explained = []
    if explain:
        from lighthouse.frame.explain import explain as explain_lines

        explained = explain_lines(scene)
    path, chosen = target.final(scene.render.format)
    digest = scene_hash(scene, session.search)
    if skip_existing and written_hash(path) == digest:
        return Prepared(warnings, explained, lambda: path)
    request = png_request(scene, chosen)
    drawn = session.draw(scene, encode=request)  # 8-bit PNG: encoded on the GPU, bytes read back
    empty = session.nothing_visible(scene)
    if empty and strict:
        raise RenderError(empty)
    if empty:
        warnings.append(empty)
    if request is not None and not drawn.finite:
        raise RenderError(not_finite(path))
    pixels, image = (drawn.pixels, None) if request is not None else (None, drawn.image)

    def write() -> Path:
        return write_scene_output(scene, path, chosen, image, pixels, {KEY: digest})

    return Prepared(warnings, explained, write)


def as_error(exc: BaseException, scene_path: Path) -> BaseException:
    """A write's OSError in the words the error boundary prints; any other exception as it is."""
    if isinstance(exc, OSError):  # a read-only folder, a file where a folder must be, ...
        return RenderError(f"{scene_path}: cannot write the image: {written_error(exc)}")
    return exc


@dataclass
class Outcome:
    """One scene's result from a worker, as the parent prints it (picklable)."""

    index: int
    path: str | None = None
    warnings: list[str] = field(default_factory=list)
    explained: list[str] = field(default_factory=list)
    error: str | None = None  # the one line the boundary prints (its "error: " prefix aside)
    internal: bool = False  # a bug: printed as an internal error, not "error: ..."
    exit_code: int = 0


_session = None  # the worker's own


def _start_worker(backend, search, allow=()) -> None:
    global _session
    import atexit

    from lighthouse.frame import Renderer

    _session = Renderer(backend, search, allow)
    atexit.register(_session.close)


def _work(task) -> Outcome:
    return work(_session, task)


def work(session, task) -> Outcome:
    """One scene rendered and written by ``session``, its result (or its failure) as an Outcome:
    what a worker process (here) or a Dask worker (jobs/cluster.py) sends back."""
    index, scene_path, target, overrides, explain, strict, skip_existing, traceback = task
    out = Outcome(index)
    try:
        prepared = prepare(session, scene_path, target, overrides, explain, strict, skip_existing)
        out.warnings, out.explained = prepared.warnings, prepared.explained
        out.path = str(prepared.write())
    except Exception as exc:  # reported by the parent, the batch goes on
        exc = as_error(exc, scene_path)
        if traceback:
            import traceback as tb

            out.error, out.internal, out.exit_code = "".join(tb.format_exception(exc)).rstrip(), True, 1
        elif isinstance(exc, LighthouseError):
            out.error, out.exit_code = str(exc), exc.exit_code
        else:
            out.error, out.internal, out.exit_code = internal_error(exc, scene_path), True, 1
    return out


def in_workers(
    jobs: int,
    work: Callable,
    tasks: list[tuple],
    backend,
    search,
    emit: Callable,
    traceback: bool = False,
    allow: tuple = (),
) -> None:
    """``work(index, *task, traceback)`` for each of ``tasks`` in one of ``jobs`` worker processes
    (each with its own Renderer), ``emit`` getting the results in the tasks' order. At most
    ``2 jobs`` tasks are submitted at a time (memory stays bounded). On an exception here (a
    signal), the tasks not started are cancelled and those under way finish and are emitted (an
    image they wrote is complete and has its line), then it propagates."""
    import multiprocessing
    from collections import deque
    from concurrent.futures import ProcessPoolExecutor

    from lighthouse.signals import held, result_of

    context = multiprocessing.get_context("spawn")
    pool = ProcessPoolExecutor(
        jobs, mp_context=context, initializer=_start_worker, initargs=(backend, search, allow)
    )
    pending: deque = deque()
    todo = iter(enumerate(tasks))
    try:
        while True:
            while len(pending) < 2 * jobs:  # bounded: a few tasks queued per worker
                item = next(todo, None)
                if item is None:
                    break
                index, task = item
                with held():  # submitted and remembered together: a signal between would lose it
                    pending.append(pool.submit(work, (index, *task, traceback)))
            if not pending:
                return
            result = result_of(pending[0])  # a signal raised between waits, never inside one
            with held():  # taken off the queue and emitted together
                pending.popleft()
                emit(result)
    except BaseException:
        with held():
            # What has not started is dropped; what has finishes (its image complete); then each
            # finished one is emitted in order, so every image written has its line.
            pool.shutdown(wait=True, cancel_futures=True)
            for future in pending:
                if future.done() and not future.cancelled() and future.exception() is None:
                    emit(future.result())
        raise
    finally:
        pool.shutdown(wait=True, cancel_futures=True)


def run_in_workers(
    jobs: int,
    tasks: list[tuple],
    backend,
    search,
    emit: Callable[[Outcome], None],
    traceback: bool = False,
    allow: tuple = (),
) -> None:
    """Each of ``tasks`` (scene path, target, overrides, explain, strict) rendered and written by
    one of ``jobs`` worker processes; ``emit`` gets the outcomes in the tasks' order. ``allow``:
    folders the scenes may read beyond their own (lighthouse/scene/access.py)."""
    in_workers(jobs, _work, tasks, backend, search, emit, traceback, allow)


def worker_session():
    """The Renderer of this worker process (made by in_workers' initializer)."""
    return _session
