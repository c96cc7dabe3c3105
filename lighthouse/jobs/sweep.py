"""The cells of a comparison: one scene rendered at every combination of varied settings, in one
session, each timed, with its exact reference and its error when asked."""

from __future__ import annotations

import time
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from lighthouse import limits
from lighthouse.errors import LighthouseError, SceneError, internal_error
from lighthouse.metrics import ErrorStats, difference, error_stats
from lighthouse.scene.resolve import resolve
from lighthouse.scene.vary import LeftOut, Vary, cell_overrides, footnotes, load_cell, parse_vary

TIMED_FRAMES = 3  # the time under a cell is the median of these, after a warm-up frame


@dataclass
class CellResult:
    index: tuple[int, ...]
    settings: dict[str, str]
    image: np.ndarray | None = None
    coverage: np.ndarray | None = None  # (H, W) bool
    failed: str | None = None
    exit_code: int = 0  # of its failure: 2 bad input (a file it reads), 1 a failed render
    seconds: float | None = None
    reference: np.ndarray | None = None
    stats: ErrorStats | None = None  # against its own exact reference
    diff: np.ndarray | None = None  # in 8-bit steps, against the reference or the baseline
    left_out: tuple[LeftOut, ...] = ()  # settings this cell cannot use, left out of it
    warnings: tuple[str, ...] = ()  # its scene's
    no_reference: str | None = None  # why the exact reference cannot know this cell (custom shading)
    outline_pixels: int = 0  # the pixels its outlines draw, left out of its error (the reference has none)


@dataclass
class Sweep:
    varies: list[Vary]
    cells: dict[tuple[int, ...], CellResult] = field(default_factory=dict)
    seconds: float = 0.0
    name: str = ""
    size: tuple[int, int] = (0, 0)

    def footnotes(self) -> list[str]:
        """What some cells left out, and their scenes' warnings, each once with how many cells."""
        warned: dict[str, int] = {}
        for cell in self.cells.values():
            for w in dict.fromkeys(cell.warnings):
                warned[w] = warned.get(w, 0) + 1
        notes = footnotes([cell.left_out for cell in self.cells.values()])
        outlined = sum(cell.outline_pixels > 0 for cell in self.cells.values())
        if outlined:
            notes.append(
                f"outlines: the exact reference draws none, so the error figures of {outlined} "
                f"cell{'s' if outlined != 1 else ''} leave out the pixels their outlines cover"
            )
        return notes + [f"warning ({n} cell{'s' if n != 1 else ''}): {w}" for w, n in warned.items()]


def _fail(cell: CellResult, exc: Exception, traceback: bool) -> None:
    """A cell's failure as its tile shows it; anything unexpected is a bug, named as one (raised
    under --traceback)."""
    if isinstance(exc, LighthouseError):
        cell.failed, cell.exit_code = str(exc).splitlines()[0], exc.exit_code
    elif traceback:
        raise exc
    else:
        cell.failed, cell.exit_code = internal_error(exc), 1


def no_reference(scene) -> str | None:
    """Why the exact reference has no image of ``scene``: it knows the built-in models, not yours
    (exact/rays.py shares no code with the renderer, GLSL least of all)."""
    custom = [n.name for n in scene.nodes if n.model_file is not None]
    if not custom:
        return None
    return f"no exact reference: custom shading is your own GLSL ({custom[0]})"


def outline_pixels(session, scene, image: np.ndarray, covered: np.ndarray) -> np.ndarray | None:
    """(H, W) bool: the pixels the scene's outlines change (its image against the same scene drawn
    with none), None for a scene without outlines. The exact reference draws no outline, so these
    pixels are no error of the shading (an outlined cell's figures were its outline's ring)."""
    from dataclasses import replace

    if scene.post_outline is None and all(n.outline is None for n in scene.nodes):
        return None
    plain = replace(scene, post_outline=None, nodes=tuple(replace(n, outline=None) for n in scene.nodes))
    drawn = session.draw(plain, coverage=True)
    return np.any(image != drawn.image, axis=-1) | (covered != (drawn.coverage > 0))


def _render_cell(
    session, scene, cell: CellResult, reference: bool, traceback: bool, flip: bool = False
) -> CellResult:
    """One cell rendered and timed, with its error against its exact reference where asked (and
    FLIP's beside it with ``flip``)."""
    from lighthouse.exact.scene import reference_image

    try:
        # The first draw of a program also JIT-compiles it on llvmpipe: time warm frames only.
        drawn = session.draw(scene, coverage=True)  # the errors need each cell's coverage
        cell.image = np.ascontiguousarray(drawn.image)
        cell.coverage = drawn.coverage > 0
        times = []
        for _ in range(TIMED_FRAMES):
            t = time.perf_counter()
            session.render(scene)
            times.append(time.perf_counter() - t)
        cell.seconds = float(np.median(times))
        if reference and cell.no_reference is None:
            ref = reference_image(scene)
            cell.reference = ref.rgba
            compared = cell.coverage
            outlined = outline_pixels(session, scene, cell.image, cell.coverage)
            if outlined is not None:  # the reference draws no outline: its ring would be the error
                compared = cell.coverage & ~outlined
                cell.outline_pixels = int(outlined.sum())
            cell.stats = error_stats(
                cell.image, ref.rgba, compared, ref.mask, expected_objects=ref.object_index, flip=flip
            )
    except Exception as exc:
        _fail(cell, exc, traceback)
    return cell


def _cell_work(task) -> CellResult:
    """A cell in a worker process (lighthouse/jobs/batch.in_workers): loaded, resolved, rendered."""
    from lighthouse.jobs.batch import worker_session

    _, path, cell_sets, cell, reference, flip, traceback = task
    session = worker_session()
    try:
        scene = resolve(load_cell(Path(path), cell_sets)[0], session.resources)
    except Exception as exc:
        _fail(cell, exc, traceback)
        return cell
    return _render_cell(session, scene, cell, reference, traceback, flip)


def part_cells(indices: list[tuple], base, shard) -> set[tuple]:
    """The cells of ``shard`` (lighthouse/shards.py): rank mod N in the cells' order, or with a
    baseline whole groups (a difference map needs its baseline's floats in the same process)."""
    if shard is None:
        return set(indices)
    if base is None:
        return {i for rank, i in enumerate(indices) if rank % shard.count == shard.index}
    groups = list(dict.fromkeys(_group(i, base) for i in indices))
    chosen = {g for rank, g in enumerate(groups) if rank % shard.count == shard.index}
    return {i for i in indices if _group(i, base) in chosen}


def _group(index: tuple, base: tuple[int, int]) -> tuple:
    """The cells that share a baseline: the index without the baseline's key."""
    return index[: base[0]] + index[base[0] + 1 :]


def _in_order(scenes: dict, base) -> list:
    """The cells to render: each group's baseline first, the groups one after another, so that
    only one baseline's float image is kept for the differences."""
    items = list(scenes.items())
    if base is None:
        return items
    return sorted(items, key=lambda kv: (_group(kv[0], base), kv[0][base[0]] != base[1], kv[0]))


def _reduce(cell: CellResult, keep_reference: bool) -> None:
    """A rendered cell reduced to what a PNG sheet draws: the 8-bit tiles, not the floats."""
    from lighthouse.output.sheet import tile_8bit

    if cell.image is not None:
        cell.image = tile_8bit(cell.image)
    cell.coverage = None
    cell.reference = tile_8bit(cell.reference) if keep_reference and cell.reference is not None else None


def parse_baseline(text: str | None, varies: list[Vary]) -> tuple[int, int] | None:
    """``key=value`` of a varied key: (which key, which value)."""
    if text is None:
        return None
    key, _, value = text.partition("=")
    for k, v in enumerate(varies):
        if v.key == key:
            if value in v.texts:
                return k, v.texts.index(value)
            raise SceneError(
                f"--baseline {text}: {value!r} is not one of {key}'s values ({', '.join(v.texts)})"
            )
    raise SceneError(f"--baseline {text}: {key} is not a varied key ({', '.join(v.key for v in varies)})")


def sweep(
    session,
    path: Path,
    vary_options: list[str],
    overrides: list,
    reference: bool,
    diff: bool,
    baseline: str | None,
    progress=None,
    traceback: bool = False,
    floats: bool = True,
    jobs: int = 1,
    shard=None,
    flip: bool = False,
) -> Sweep:
    """Validate every cell first (bad input stops everything), then render them all. ``floats``:
    keep each cell's float image (an EXR sheet); else each cell is reduced to what a PNG sheet
    draws (its 8-bit sRGB tile, its difference map, its error figures) as soon as it is rendered,
    so memory follows the sheet's pixels, not the cells' floats (issue #12). ``jobs`` > 1: the
    cells rendered (and their references computed) in that many worker processes. ``flip``: each
    cell's FLIP against its reference beside its RMSE (needs ``reference``)."""
    from lighthouse.exact.scene import reference_inputs

    varies = [parse_vary(v) for v in vary_options]
    if len({v.key for v in varies}) != len(varies):
        raise SceneError("--vary: each key once")
    base = parse_baseline(baseline, varies)
    if diff and base is None and not reference:
        raise SceneError("--diff needs --reference analytic or --baseline key=value")
    if flip and not reference:
        raise SceneError("--flip compares each cell with its exact reference: give --reference analytic")
    if flip:  # before anything runs: a plain install has no FLIP
        from lighthouse.metrics import require_flip

        require_flip()
    result = Sweep(varies)
    scenes, files, sets_of = {}, [], {}
    for index in cell_overrides(varies):
        cell_sets = list(overrides) + [
            ("--vary", v.assignment(i)) for v, i in zip(varies, index, strict=True)
        ]
        file, left_out = load_cell(Path(path), cell_sets)
        sets_of[index] = cell_sets
        files.append(file)
        cell = result.cells[index] = CellResult(
            index, {v.key: v.texts[i] for v, i in zip(varies, index, strict=True)}, left_out=left_out
        )
        try:  # what the cell reads (meshes, images) and builds fails that cell alone: an error tile
            scenes[index] = resolve(file, session.resources)
            cell.no_reference = no_reference(scenes[index]) if reference else None
            if reference and cell.no_reference is None:
                reference_inputs(scenes[index])  # a mesh with no exact answer fails here, before rendering
        except Exception as exc:
            _fail(cell, exc, traceback)
            scenes.pop(index, None)
            continue
        cell.warnings = scenes[index].warnings
    too_much = limits.sheet_problem([tuple(f.scene.render.size) for f in files], reference, diff, floats)
    if too_much:  # before any cell renders: every cell is kept until the sheet is drawn
        raise SceneError(f"--vary: {too_much}")
    for v in varies:  # varying a key no cell can use compares nothing: as a plain render, refused
        unused = [next((o for o in c.left_out if o.path == v.key), None) for c in result.cells.values()]
        if all(unused):
            raise SceneError(f"--vary {v.key}: {unused[0].reason} (in every cell)")
    result.name, result.size = files[0].name, tuple(files[0].scene.render.size)
    column = 1 if len(varies) > 1 else 0  # the reference column shows the first column's references
    start = time.perf_counter()
    baselines: dict[tuple, np.ndarray] = {}  # the float image of the group's baseline cell, while needed
    mine = part_cells(list(result.cells), base, shard)
    ordered = [item for item in _in_order(scenes, base) if item[0] in mine]

    def finish(index: tuple, cell: CellResult) -> None:
        """A rendered cell's difference map, then (a PNG sheet) its reduction to 8-bit tiles."""
        nonlocal baselines
        result.cells[index] = cell
        if diff:
            if base is not None:
                group = _group(index, base)
                if index[base[0]] == base[1]:
                    baselines = {group: cell.image}  # the groups come one after another
                target = baselines.get(group)
            else:
                target = cell.reference
            if cell.image is not None and target is not None and target.shape == cell.image.shape:
                cell.diff = difference(cell.image, target).astype(np.float16)
        if not floats:
            _reduce(cell, keep_reference=index[column] == 0)

    shown = iter(progress(ordered)) if progress else iter(ordered)
    if jobs > 1:
        tasks = [(str(path), sets_of[index], result.cells[index], reference, flip) for index, _ in ordered]

        def emit(cell: CellResult) -> None:
            index, _ = next(shown)
            kept = result.cells[index]
            cell.left_out, cell.warnings = kept.left_out, kept.warnings
            finish(index, cell)

        from lighthouse.jobs.batch import in_workers

        in_workers(jobs, _cell_work, tasks, session.backend, session.search, emit, traceback)
        for _ in shown:  # the progress bar to its end
            pass
    else:
        for index, scene in shown:
            finish(index, _render_cell(session, scene, result.cells[index], reference, traceback, flip))
    result.seconds = time.perf_counter() - start
    if shard is not None:  # a part of an array job: its cells alone (jobs/sweep_parts.py)
        result.cells = {i: c for i, c in result.cells.items() if i in mine}
    return result
