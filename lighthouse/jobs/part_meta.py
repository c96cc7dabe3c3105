"""The JSON document of a compare part (``meta`` in its .npz) checked against its own schema (issue
#22): the comparison it belongs to (its --vary options parsed again, under the scene's bounds) and
each cell's index, settings, failure, time and figures, every key known and typed. The shapes of the
cells' arrays follow from it (lighthouse/jobs/sweep_parts.py)."""

from __future__ import annotations

import functools
from dataclasses import dataclass, fields

from lighthouse.errors import SceneError
from lighthouse.metrics import ErrorStats
from lighthouse.part_schema import (
    MAX_PART_JSON_BYTES,
    Spec,
    Where,
    boolean,
    const,
    dict_of,
    integer,
    list_of,
    nullable,
    number,
    record,
    shard,
    text,
)
from lighthouse.scene.vary import LeftOut, Vary, parse_vary

KIND = "lighthouse compare part"
MAX_SIDE = (
    2**31 - 1
)  # a cell's width or height: OpenGL's sizes are signed 32-bit (the sheet's budget bounds both)


def _long_text(value: object, where: Where) -> str:
    """A --vary or --set option: as long as the user typed it (parsed again under the YAML bounds)."""
    return text(value, where, MAX_PART_JSON_BYTES)


def _typed(annotation: object) -> Spec:
    """The spec of a dataclass field, from its annotation: the writer's own types, never listed twice."""
    name = getattr(annotation, "__name__", annotation)
    return {"int": integer(), "float": number(), "str": text, "float | None": nullable(number())}[name]


def _scalar(value: object, where: Where) -> object:
    if isinstance(value, str):
        return text(value, where)
    if isinstance(value, int) and not isinstance(value, bool) and abs(value) < 2**63:
        return value
    raise where.expected("a string or a whole number", value)


def _info(value: object, where: Where) -> dict:
    """The renderer's description (the footer names GL_RENDERER and backend)."""
    info = dict_of(nullable(_scalar))(value, where)
    for key in ("backend", "GL_RENDERER"):
        if key not in info:
            raise where.at(key).error("missing")
        text(info[key], where.at(key))
    return info


def _a_cell(value: object, where: Where) -> object:
    if not isinstance(value, dict):
        raise where.expected("an object (a cell)", value)
    return value


TOP = record(
    {
        "kind": const(KIND),
        "version": text,
        "scene": text,
        "varies": list_of(_long_text, least=1),
        "overrides": list_of(_long_text),
        "reference": boolean,
        "diff": boolean,
        "baseline": nullable(text),
        "shard": shard,
        "info": _info,
        "name": text,
        "size": list_of(integer(1, MAX_SIDE), length=2),
        "seconds": number(),
        "cells": list_of(_a_cell),
    }
)
CELL = record(
    {
        "index": list_of(integer()),
        "settings": dict_of(text),
        "failed": nullable(text),
        "exit_code": integer(0, 2),
        "seconds": nullable(number()),
        "stats": nullable(record({f.name: _typed(f.type) for f in fields(ErrorStats)})),
        "no_reference": nullable(text),
        "outline_pixels": integer(0),
        "left_out": list_of(record({f.name: _typed(f.type) for f in fields(LeftOut)})),
        "warnings": list_of(text),
    }
)


@dataclass(frozen=True)
class Meta:
    doc: dict  # checked
    varies: list[Vary]
    shard: tuple[int, int]
    size: tuple[int, int]  # (width, height) of every cell

    @property
    def cells(self) -> list[dict]:
        return self.doc["cells"]


@functools.lru_cache(maxsize=256)
def _parsed(option: str) -> Vary:
    """A --vary option parsed (pure, and the same in every part of one comparison: parsed once)."""
    return parse_vary(option)


def _varies(options: list[str], where: Where) -> list[Vary]:
    varies = []
    for i, option in enumerate(options):
        try:
            varies.append(_parsed(option))
        except SceneError as exc:
            raise where.at(i).error(str(exc)) from None
        if varies[-1].key in {v.key for v in varies[:-1]}:
            raise where.at(i).error(f"--vary {varies[-1].key}: each key once")
    return varies


def _cell(value: dict, where: Where, varies: list[Vary]) -> dict:
    cell = CELL(value, where)
    index = cell["index"]
    if len(index) != len(varies):
        raise where.at("index").expected(f"a list of {len(varies)} (one place a --vary)", index)
    for j, (i, v) in enumerate(zip(index, varies, strict=True)):
        if i >= len(v.values):
            raise where.at("index").at(j).expected(f"a place from 0 to {len(v.values) - 1} in {v.key}", i)
    settings = {v.key: v.texts[i] for v, i in zip(varies, index, strict=True)}
    if cell["settings"] != settings:
        raise where.at("settings").error(f"not the settings of the cell {index} ({_listed(settings)})")
    if (cell["failed"] is None) != (cell["exit_code"] == 0):
        wanted = "0 for a cell that did not fail" if cell["failed"] is None else "1 or 2 for a failed cell"
        raise where.at("exit_code").expected(wanted, cell["exit_code"])
    return cell


def _listed(settings: dict) -> str:
    from lighthouse.limits import cut

    return cut(", ".join(f"{k}={v}" for k, v in settings.items()), 200)


def check_meta(doc: object, where: Where) -> Meta:
    """``doc``, a part's JSON, checked: a SceneError naming the file and the field, or its Meta."""
    made = "a part made by compare --shard K/N"
    if not isinstance(doc, dict):
        raise where.expected(f"an object ({made})", doc)
    if doc.get("kind") != KIND:
        raise where.at("kind").expected(f'"{KIND}" ({made})', doc.get("kind"))
    doc = TOP(doc, where)
    varies = _varies(doc["varies"], where.at("varies"))
    if doc["baseline"] is not None:
        from lighthouse.jobs.sweep import parse_baseline

        try:
            parse_baseline(doc["baseline"], varies)
        except SceneError as exc:
            raise where.at("baseline").error(str(exc)) from None
    at = where.at("cells")
    doc["cells"] = [_cell(c, at.at(n), varies) for n, c in enumerate(doc["cells"])]
    width, height = doc["size"]
    return Meta(doc, varies, doc["shard"], (width, height))
