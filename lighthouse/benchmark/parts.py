"""The parts of an array job's bench (``bench --shard K/N``) joined back into one run's rows and
extras, for ``lighthouse merge``: every part once, of one suite, in the suite's order."""

from __future__ import annotations

import json
from pathlib import Path

from lighthouse.errors import SceneError
from lighthouse.shards import check_parts

KIND = "lighthouse bench part"


def read_part(path: Path) -> dict:
    try:
        document = json.loads(path.read_text())
    except (OSError, ValueError, UnicodeDecodeError) as exc:
        raise SceneError(f"{path}: not a bench part file ({exc})") from None
    if not isinstance(document, dict) or document.get("kind") != KIND:
        raise SceneError(f"{path}: not a bench part file (made by bench --shard K/N)")
    return document


def merge_bench(paths: list[Path]) -> tuple[list, dict, dict]:
    """(rows in the suite's order, part 0's extras, part 0's machine) of the parts in ``paths``."""
    parts = [(read_part(p), p) for p in paths]
    first, first_path = parts[0]
    for doc, p in parts[1:]:
        for key in ("quick", "version"):
            if doc.get(key) != first.get(key):
                raise SceneError(f"{p}: another bench than {first_path} ({key} differs)")
    check_parts([tuple(doc["shard"]) for doc, _ in parts])
    rows = sorted((row for doc, _ in parts for row in doc["rows"]), key=lambda r: r["rank"])
    zero = next(doc for doc, _ in parts if doc["shard"][0] == 0)
    return [{k: v for k, v in r.items() if k != "rank"} for r in rows], zero["extras"], zero["meta"]
