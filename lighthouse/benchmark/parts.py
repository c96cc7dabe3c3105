"""The parts of an array job's bench (``bench --shard K/N``) joined back into one run's rows and
extras, for ``lighthouse merge``: every part once, of one suite, in the suite's order.

A part comes back from other machines, so it is outside input (issue #22): a regular file within
the JSON bound, read within the nesting bound (lighthouse/part_schema.py), each row checked against
its configuration in the suite (its rank, the fields of Config and Measurement with their types) and
the extras against the shape publish_bench reads; every failure one line naming the file and field.
"""

from __future__ import annotations

import functools
from dataclasses import fields
from pathlib import Path

from lighthouse.benchmark.measure import Measurement
from lighthouse.benchmark.suite import Config, builtin_suite
from lighthouse.part_schema import (
    MAX_PART_JSON_BYTES,
    Spec,
    Where,
    boolean,
    check_part_file,
    const,
    dict_of,
    each_part_once,
    integer,
    list_of,
    nullable,
    number,
    read_json,
    record,
    same,
    shard,
    text,
)

KIND = "lighthouse bench part"


def _typed(annotation: object) -> Spec:
    """A row field's spec from its dataclass annotation: the writer's own types, never listed twice."""
    name = str(getattr(annotation, "__name__", annotation)).replace(" ", "")
    specs = {"int": integer(), "float": number(), "str": text, "float|None": nullable(number())}
    return specs[name]


ROW = record({f.name: _typed(f.type) for f in (*fields(Config), *fields(Measurement))} | {"rank": integer()})
TIMES = dict_of(number())  # a method or a light count: its median draw time (ms)
AUTO = record(
    {
        **{k: number() for k in ("auto_ms", "fixed_ms", "speedup", "auto_rmse_steps", "fixed_rmse_steps")},
        **{k: number() for k in ("auto_vs_fixed_max_steps", "auto_vs_fixed_rmse_steps")},
        "auto_triangles": integer(),
        "fixed_triangles": integer(),
        "auto_details": list_of(nullable(integer())),
    }
)
EXTRAS = record(  # lighthouse/benchmark/extras.py's results, as publish_bench and the tables read them
    {
        "cel": record({"size": integer(1), "draw_ms": TIMES}),
        "outlines": record({"size": integer(1), "draw_ms": TIMES}),
        "lights": record({"size": integer(1), "draw_ms": TIMES, "screen_draw_ms": TIMES}),
    },
    {"auto": dict_of(AUTO)},
)


@functools.cache
def _machine_spec() -> Spec:
    """The machine of report.machine(): its own keys, each a string or null (the core count a number)."""
    from lighthouse.benchmark.report import machine

    return record({k: nullable(integer(1) if k == "cpu_count" else text) for k in machine({})})


def _machine(value: object, where: Where) -> dict:
    return _machine_spec()(value, where)


TOP = record(
    {
        "kind": const(KIND),
        "version": text,
        "shard": shard,
        "quick": boolean,
        "meta": _machine,
        "rows": list_of(ROW),
        "extras": nullable(EXTRAS),
    }
)


def _check_rows(doc: dict, where: Where) -> None:
    """Part k of n holds the suite's configurations k, k + n, ... once each, each row that of its rank."""
    k, n = doc["shard"]
    suite = builtin_suite(doc["quick"])
    seen: set[int] = set()
    for i, row in enumerate(doc["rows"]):
        at = where.at("rows").at(i)
        rank = row["rank"]
        if rank >= len(suite) or rank % n != k:
            span = f"{k}, {k + n}, ... below {len(suite)}"
            raise at.at("rank").expected(f"a configuration of part {k} of {n} ({span})", rank)
        if rank in seen:
            raise at.at("rank").error(f"configuration {rank} is there twice")
        seen.add(rank)
        for key, value in suite[rank].as_dict().items():
            if row[key] != value:
                raise at.at(key).expected(f"{value!r}, as configuration {rank} of the suite is", row[key])
    wanted = len(range(k, len(suite), n))
    if len(seen) != wanted:
        raise where.at("rows").expected(f"the {wanted} configurations of part {k} of {n}", doc["rows"])
    if (k == 0) != (doc["extras"] is not None):
        raise where.at("extras").error(
            "missing: part 0 measures the extras"
            if k == 0
            else "expected null: only part 0 measures the extras"
        )


def read_part(path: Path) -> dict:
    """A bench part, every field checked."""
    where = Where(path)
    check_part_file(path, "bench part", MAX_PART_JSON_BYTES)  # a FIFO would block the read
    try:
        data = path.read_bytes()
    except OSError as exc:
        raise where.error(f"cannot read bench part: {exc.strerror or exc}") from None
    document = read_json(data, where)
    if not isinstance(document, dict) or document.get("kind") != KIND:
        got = document.get("kind") if isinstance(document, dict) else document
        raise where.at("kind").expected(f'"{KIND}" (not a bench part file, made by bench --shard K/N)', got)
    document = TOP(document, where)
    _check_rows(document, where)
    return document


def merge_bench(paths: list[Path]) -> tuple[list, dict, dict]:
    """(rows in the suite's order, part 0's extras, part 0's machine) of the parts in ``paths``."""
    parts = [(Where(p), read_part(Path(p))) for p in paths]
    same(parts, ("quick", "version"), "bench")
    each_part_once([(where, doc["shard"]) for where, doc in parts])
    rows = sorted((row for _, doc in parts for row in doc["rows"]), key=lambda r: r["rank"])
    zero = next(doc for _, doc in parts if doc["shard"][0] == 0)
    return [{k: v for k, v in r.items() if k != "rank"} for r in rows], zero["extras"], zero["meta"]
