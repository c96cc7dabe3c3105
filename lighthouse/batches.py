"""Scene files to image files, as ``lighthouse render`` does it, from Python: ``render_files``.

    import lighthouse
    batch = lighthouse.render_files(["a.yaml", "b.yaml"], "out/", jobs=2)
    batch.exit_code, batch.written, [r.error for r in batch.failed]

The command is a thin user of this: it turns its options into these arguments and prints what
``on_result`` hands it. One batch runs in this process (one Renderer, each image compressed and
written in a background thread while the next renders), in ``jobs`` worker processes, or on a Dask
cluster (``dask``, an address); in each case ``on_result`` gets one ``Outcome`` a scene, in the
batch's order, and a failing scene is reported there while the others go on.
"""

from __future__ import annotations

from collections import Counter
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from pathlib import Path

from lighthouse.errors import LighthouseError, SceneError, internal_error
from lighthouse.jobs.batch import Outcome, as_error
from lighthouse.output.targets import Target, output_targets


@dataclass
class Batch:
    """What a batch did: images written (or kept by ``skip_existing``), the scenes that failed
    (their Outcomes), and the exit status the command gives (2 for bad input over 1 for a failed
    render over 0). ``stats``: the one process's Renderer counters (programs compiled, reused)."""

    written: int = 0
    failed: list[Outcome] = field(default_factory=list)
    exit_code: int = 0
    stats: dict = field(default_factory=dict)
    backend: str | None = None

    def add(self, outcome: Outcome) -> None:
        if outcome.error is None:
            self.written += 1
        else:
            self.failed.append(outcome)
            self.exit_code = max(self.exit_code, outcome.exit_code)


def output_paths(scenes: Sequence[Path], text: str | None, fmt: str | None, overrides=()) -> list[Target]:
    """Where each scene is written (lighthouse.output.targets). ``text`` is -o as typed. Two scenes
    that would write the same file are an error here, before anything renders: in a folder only
    scenes of one stem can collide, so only those are loaded now, for their render.format, which
    then holds for their render."""
    targets = output_targets(text, [s.stem for s in scenes], fmt)
    stems = Counter(t.path for t in targets)
    targets = [
        t.decided(_scene_format(s, overrides)) if t.fmt is None and stems[t.path] > 1 else t
        for s, t in zip(scenes, targets, strict=True)
    ]
    writers: dict[Path, tuple[Path, list[Path]]] = {}  # resolved -> (as shown, scenes)
    for s, t in zip(scenes, targets, strict=True):
        if t.fmt is not None:  # undecided: a stem of its own, or a scene that fails to load
            path = t.final_path(t.fmt)  # whether a file can go there is each write's to say
            writers.setdefault(path.resolve(), (path, []))[1].append(s)
    clashes = [
        f"{', '.join(map(str, group[:-1]))} and {group[-1]} would {'both' if len(group) == 2 else 'all'} "
        f"write {path}"
        for path, group in writers.values()
        if len(group) > 1
    ]
    if clashes:
        raise SceneError(
            f"{'; '.join(clashes)}: nothing was rendered (rename one, or render them to separate folders)"
        )
    return targets


def _scene_format(path: Path, overrides) -> str | None:
    """The scene's render.format (after --set), or None when it does not load: the render loop
    loads it again and reports why, as for any scene."""
    from lighthouse.scene import load_scene

    try:
        return load_scene(path, overrides).scene.render.format
    except Exception:  # whatever it is, it is that scene's failure, reported in its turn
        return None


def render_files(
    scenes: Sequence[str | Path],
    output: str | Path | None = None,
    *,
    set=None,
    size: tuple[int, int] | None = None,
    format: str | None = None,
    glsl: str | Path | None = None,
    jobs: int = 1,
    dask: str | None = None,
    skip_existing: bool = False,
    strict: bool = False,
    explain: bool = False,
    on_result: Callable[[Outcome], None] | None = None,
    backend: str | None = None,
    raise_errors: bool = False,
    targets: Sequence[Target] | None = None,
    allow_read: Sequence[str | Path] = (),
) -> Batch:
    """Render each of ``scenes`` (YAML files) into ``output`` (a file for one scene, else a folder;
    None: the working directory) with ``set`` (a mapping of key paths to values, or "key=value"
    strings) and ``size`` (width, height), as ``lighthouse render``.

    ``jobs`` > 1: that many worker processes, each with its own context; ``dask``: the workers of
    the Dask cluster at that address (``pip install 'lighthouse-shader[dask]'``; the workers write the
    images, so they must see the same folders). ``on_result`` gets each scene's Outcome in order,
    with signals held, so an interrupt never falls between an image written and its report.
    ``raise_errors``: a scene's exception propagates (in this process; from workers, its
    traceback is the Outcome's error). ``targets``: the outputs already worked out (output_paths).
    ``allow_read``: folders the scenes may read beyond their own and the working directory, in
    this process, in workers and on a cluster alike. A bad argument is an ArgumentError."""
    from lighthouse.api import _folders, _overrides
    from lighthouse.api_arguments import flag
    from lighthouse.batch_arguments import check_batch

    scenes = check_batch(scenes, output, format, glsl, jobs, dask, backend, on_result, targets)
    allow = _folders(allow_read)
    for name, value in (("skip_existing", skip_existing), ("strict", strict), ("explain", explain)):
        flag(name, value)
    flag("raise_errors", raise_errors)
    overrides = _overrides(set, size)
    if targets is None:
        targets = output_paths(scenes, None if output is None else str(output), format, overrides)
    from lighthouse.shaders import search_path

    search = search_path(Path(glsl)) if glsl else None
    batch = Batch(backend=backend)
    report = on_result or (lambda outcome: None)

    def emit(outcome: Outcome) -> None:
        batch.add(outcome)
        report(outcome)

    tasks = [(s, t, overrides, explain, strict, skip_existing) for s, t in zip(scenes, targets, strict=True)]
    if dask:
        from lighthouse.jobs.cluster import client_for, run_on_cluster

        with client_for(dask) as client:
            run_on_cluster(client, tasks, backend, search, emit, raise_errors, allow)
    elif jobs > 1:
        from lighthouse.jobs.batch import run_in_workers

        run_in_workers(jobs, tasks, backend, search, emit, raise_errors, allow)
    else:
        _in_this_process(tasks, backend, search, emit, raise_errors, batch, allow)
    return batch


def _in_this_process(tasks, backend, search, emit, raise_errors: bool, batch: Batch, allow=()) -> None:
    """The batch in one Renderer; each image compressed and written in a background thread while
    the next renders, a bounded few waiting (lighthouse/output/writer.py). A scene that fails goes
    through the writer's queue too (a job that raises), so every report keeps the batch's order."""
    from lighthouse.frame import Renderer
    from lighthouse.jobs.batch import prepare
    from lighthouse.output.writer import ImageWriter
    from lighthouse.signals import held

    notes: dict[int, Outcome] = {}  # a scene's warnings and explanation, until its write is done

    def outcome(index: int, scene_path: Path, value, error: BaseException | None) -> Outcome:
        out = notes.pop(index, None) or Outcome(index)
        if error is None:
            out.path = str(value)
            return out
        error = as_error(error, scene_path)
        if raise_errors:
            raise error
        if isinstance(error, LighthouseError):
            out.error, out.exit_code = str(error), error.exit_code
        else:  # a bug: this scene's, reported as such
            out.error, out.internal, out.exit_code = internal_error(error, scene_path), True, 1
        return out

    def report(take) -> None:
        """The writes ``take()`` hands back, in the batch's order. Held, so that a signal never
        falls between an image taken back and its report."""
        with held():
            for d in take():
                emit(outcome(*d.key, d.value, d.error))

    writer = ImageWriter()
    with Renderer(backend, search, allow) as session:
        try:
            for index, (scene_path, target, overrides, explain, strict, skip_existing) in enumerate(tasks):
                try:
                    prepared = prepare(session, scene_path, target, overrides, explain, strict, skip_existing)
                except Exception as exc:
                    if raise_errors:
                        raise
                    writer.submit((index, scene_path), _raising(exc))
                else:
                    notes[index] = Outcome(index, warnings=prepared.warnings, explained=prepared.explained)
                    writer.submit((index, scene_path), prepared.write)
                report(writer.finished)
            report(lambda: writer.finished(wait=True))
        finally:
            report(lambda: writer.close(cancel=True))  # on an exception: the write under way finishes
        batch.stats, batch.backend = dict(session.stats), session.backend_name


def _raising(exc: BaseException) -> Callable[[], None]:
    def job() -> None:
        raise exc

    return job
