"""Comparison sheets beyond ``lighthouse.compare``: image files side by side, one part of an array
job's comparison, the parts merged, and where a sheet and its table go.

    import lighthouse
    sheet = lighthouse.compare_files(["a.png", "b.exr"], diff=True)
    path, fmt, table = lighthouse.sheet_paths("out/sheet", table=True)  # out/sheet.png, out/sheet.json
    sheet.save(path, fmt); sheet.save_table(table)

``lighthouse compare`` and ``lighthouse merge`` are these calls and their printing.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from pathlib import Path
from typing import Any

from lighthouse import api_arguments as args
from lighthouse.api import Sheet, _swept
from lighthouse.errors import ArgumentError, SceneError


def sheet_paths(
    output: str | Path | None,
    format: str | None = None,
    *,
    default: str | Path | None = None,
    table: bool = False,
) -> tuple[Path, str, Path | None]:
    """Where a sheet goes, checked before anything renders: (its path, its format, its JSON table's
    path where ``table``). ``output`` is named as -o names it (its suffix gives the format, or the
    format's suffix is added); without it, ``default`` with the format's suffix added. ``format``:
    the format asked for (default: the suffix's, else PNG)."""
    from lighthouse.output.formats import DEFAULT
    from lighthouse.output.targets import Target, check_replaceable, file_target

    if output is None and default is None:
        raise ArgumentError("output", "give the sheet's path (output) or a default")
    target = (
        file_target(Path(output), format)
        if output is not None
        else Target(Path(default), format, append=True)
    )
    path, chosen = target.final(DEFAULT)
    json_path = path.with_suffix(".json") if table else None
    if json_path is not None:
        check_replaceable(json_path)
    return path, chosen, json_path


def compare_files(
    files: Sequence[str | Path], *, diff: bool = False, baseline: str | Path | None = None
) -> Sheet:
    """Image files (PNG, EXR) side by side in one sheet, as ``lighthouse compare A.png B.exr``;
    ``diff`` adds each one's difference map to the first (or to ``baseline``, one of the files)."""
    from lighthouse.jobs.comparison import file_sheet

    paths = [Path(f) for f in args.items_of("files", files, "a list of image files")]
    sheet, table = file_sheet(paths, args.flag("diff", diff), None if baseline is None else str(baseline))
    return Sheet(sheet, table)


def compare_part(
    scene: str | Path,
    vary: Mapping[str, Sequence[Any]] | Sequence[str],
    shard: tuple[int, int],
    sheet: str | Path,
    *,
    on_warning: Callable[[str], None] | None = None,
    **options,
) -> Path:
    """Part ``shard`` = (K, N) of ``lighthouse.compare(scene, vary, **options)``'s cells (its
    keywords, each checked as there) rendered and written beside ``sheet`` as
    <sheet stem>.part-K-of-N.npz, for ``merge_sheet``; returns that path. ``on_warning`` gets the
    cells' warnings (each once) before the part is written."""
    from lighthouse.jobs.sweep_parts import part_path, write_part
    from lighthouse.shards import Shard

    pair = args.items_of("shard", shard, "a (K, N) pair: part K (0-based) of N")
    if len(pair) != 2:
        raise ArgumentError("shard", f"a (K, N) pair, not {len(pair)} items")
    count = args.whole("shard", pair[1], "a whole number of parts", 1, 2**31 - 1)
    index = args.whole("shard", pair[0], "a whole part number", 0, count - 1)
    result, inner, made = _swept(scene, vary, options, Shard(index, count, "shard="))
    for w in dict.fromkeys(w for c in result.cells.values() for w in c.warnings):
        (on_warning or (lambda _: None))(w)
    meta = {
        "scene": str(Path(made["scene"]).resolve()),
        "varies": made["varies"],
        "overrides": [str(o) for o in made["overrides"]],
        "reference": made["reference"],
        "diff": made["diff"],
        "baseline": made["baseline"],
        "shard": [index, count],
    }
    return write_part(result, part_path(Path(sheet), index, count), meta, inner.gpu_info())


def part_kind(parts: Sequence[str | Path]) -> str:
    """Which command made ``parts``: "bench" (bench --shard's .json files) or "compare" (compare
    --shard's .npz files); an error where the two are mixed."""
    from lighthouse.limits import shown_path

    paths = [Path(p) for p in args.items_of("parts", parts, "a list of part files")]
    if not paths:
        raise ArgumentError("parts", "give at least one part")
    bench = [p.suffix.lower() == ".json" for p in paths]
    if any(bench) and not all(bench):
        odd = paths[bench.index(not bench[0])]
        raise SceneError(
            f"{shown_path(odd)}: a {'bench' if bench[0] else 'compare'} part was given first: merge joins "
            "the parts of one compare --shard (.npz) or of one bench --shard (.json), not both"
        )
    return "bench" if bench[0] else "compare"


def merge_sheet(parts: Sequence[str | Path], *, keep_floats: bool = True) -> Sheet:
    """The parts of one compare --shard run (every part once) joined into its sheet and table, as one
    compare would have made them; ``keep_floats=False`` keeps only what a PNG sheet draws."""
    from lighthouse.jobs.comparison import sweep_sheet
    from lighthouse.jobs.sweep_parts import merge

    part_kind(parts)
    floats = args.flag("keep_floats", keep_floats)
    result, info, scene, reference = merge([Path(p) for p in parts], floats=floats)
    sheet, table = sweep_sheet(result, info, scene, reference)
    return Sheet(sheet, table, (), floats)
