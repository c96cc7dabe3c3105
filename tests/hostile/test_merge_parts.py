"""lighthouse merge on hostile parts (issue #22): every case the issue found, as a real file through
the CLI (a subprocess under an address-space limit: exit 2, one line naming the file and the field,
no traceback, within a time bound measured against a good merge in the same run), and a generator
that takes real parts (made by compare --shard, or bench parts by write_bench_part) and breaks them
field by field, member by member, checked in-process for speed with their time (CPU, as a ratio to
a good merge) and memory (tracemalloc's peak) bounded.

The mutations' oracle is written here from the part format's description, sharing nothing with the
schema in lighthouse/jobs/part_meta.py and lighthouse/benchmark/parts.py that it checks.
"""

from __future__ import annotations

import io
import json
import math
import os
import re
import struct
import time
import tracemalloc
import warnings
import zipfile
from pathlib import Path

import numpy as np
import pytest

from lighthouse import limits
from lighthouse.errors import SceneError
from lighthouse.jobs.part_arrays import MAX_PART_BYTES, MAX_PART_DIRECTORY_BYTES
from lighthouse.jobs.sweep_parts import merge
from lighthouse.part_schema import MAX_PART_JSON_BYTES, MAX_PART_JSON_DEPTH, MAX_PART_TEXT
from tests.helpers import run_cli
from tests.hostile.documents import REMOVED, set_in
from tests.hostile.harness import ROOT, TIME_FACTOR, lighthouse

SPHERE = ROOT / "scenes" / "reference_sphere.yaml"
VARY = ("--vary", "shading.model=lambert,phong,cel")
# A merge of these small parts runs in 512 MiB of address space (measured); a part that made it
# allocate what it claims (gigabytes, terabytes) fails with a MemoryError (exit 1) instead of exit 2.
MERGE_MEMORY = 2**30
PEAK = 16 * 2**20  # tracemalloc's peak while one mutated part is refused (a good merge: under 1 MiB)
PART = "sheet.part-1-of-2.npz"  # the part broken; part 0 is given first, as the good one


# -- real parts, and reading and writing them as plain arrays


@pytest.fixture(scope="module")
def made(tmp_path_factory) -> Path:
    """Two parts of a 3-cell comparison made by compare --shard, 8-bit (sheet.*) and float (floats.*)."""
    folder = tmp_path_factory.mktemp("parts")
    for out in ("sheet.png", "floats.exr"):
        for k in range(2):
            args = ("compare", str(SPHERE), *VARY, "--size", "12x8", "--reference", "analytic", "--diff")
            assert run_cli(*args, "--shard", f"{k}/2", "-o", str(folder / out)) == 0
    return folder


@pytest.fixture
def here(made, tmp_path, monkeypatch) -> Path:
    """A fresh folder holding the good parts, as the current directory (messages name them short)."""
    for p in made.glob("*.npz"):
        (tmp_path / p.name).write_bytes(p.read_bytes())
    monkeypatch.chdir(tmp_path)
    return tmp_path


def load(path: Path) -> tuple[dict, dict]:
    with np.load(path) as data:
        arrays = {k: data[k] for k in data.files}
    return json.loads(arrays.pop("meta").tobytes()), arrays


def save(path: Path, meta: dict | bytes, arrays: dict) -> Path:
    raw = meta if isinstance(meta, bytes) else json.dumps(meta).encode()
    np.savez(path, **arrays, meta=np.frombuffer(raw, np.uint8))
    return path


def npy(shape, descr: str = "|u1", data: bytes = b"", fortran: bool = False) -> bytes:
    """An .npy member: a header claiming ``shape`` and ``descr``, then ``data`` (whatever it claims)."""
    buf = io.BytesIO()
    np.lib.format.write_array_header_1_0(buf, {"descr": descr, "fortran_order": fortran, "shape": shape})
    return buf.getvalue() + data


def rezip(src: Path, dst: Path, replace: dict[str, bytes | None] | None = None, extra=()) -> Path:
    """``src``'s members into ``dst``, some replaced (None: left out), ``extra`` (name, bytes) added."""
    replace = replace or {}
    with zipfile.ZipFile(io.BytesIO(src.read_bytes())) as z, zipfile.ZipFile(dst, "w") as out:
        for info in z.infolist():
            data = replace.get(info.filename, z.read(info.filename))
            if data is not None:
                out.writestr(info.filename, data)
        for name, data in extra:
            out.writestr(name, data)
    return dst


# -- the bounds every refusal is held to


def refused(call, name: str, field: str) -> str:
    """``call()`` raises one SceneError line beginning ``name: field``."""
    with pytest.raises(SceneError) as caught:
        call()
    line = str(caught.value)
    assert "\n" not in line and line.startswith(f"{name}: {field}"), (field, line)
    return line


class Bounded:
    """CPU time as a ratio to a good merge measured here (another engineer's load on the shared
    cores does not count against it), and tracemalloc's peak, of each refusal."""

    def __init__(self, good) -> None:
        self.baseline = self._measured(good, traced=False)
        # tracemalloc triples the CPU a merge takes: a traced refusal is held to a traced merge
        # (an untraced baseline let a 3-times-slower refusal of a cheap field fail under load).
        self.baseline_traced = self._measured(good, traced=True)

    @staticmethod
    def _measured(good, traced: bool) -> float:
        runs = []
        for _ in range(3):
            if traced:
                tracemalloc.start()
            t = time.process_time()
            try:
                good()
            finally:
                runs.append(time.process_time() - t)
                if traced:
                    tracemalloc.stop()
        return max(runs)

    def refused(self, call, name: str, field: str, traced: bool = True) -> str:
        """As ``refused``, in time; ``traced``: its memory too (tracemalloc costs 3 times the CPU, so
        the field-by-field tests trace the counts and sizes, where a claim could cost memory)."""
        if traced:
            tracemalloc.start()
        t = time.process_time()
        try:
            line = refused(call, name, field)
        finally:
            took = time.process_time() - t
            peak = tracemalloc.get_traced_memory()[1] if traced else 0
            tracemalloc.stop()
        baseline = self.baseline_traced if traced else self.baseline
        assert took < TIME_FACTOR * baseline, (field, took, baseline)
        assert peak < PEAK, (field, peak)
        return line


# -- the compare part's fields, and the values that are wrong for each (the oracle)

NAN, INF = float("nan"), float("inf")
# One value of each kind a field can be wrong with (INF, written by json.dumps as Infinity, reads as
# NaN does; the literal 1e400, which reads as a float infinity, is in test_a_number_past_float64).
POOL = [None, True, 0, -1, 1.5, NAN, 10**30, "ab", "", "x\ny", [], [[[]]], {}, {"a": 1}]
# Fields that are counts or sizes, where a claim could cost memory: their refusals are traced.
COUNTS = {"shard", "size", "cells", "index", "varies", "rows", "rank", "triangles", "pixels"}


def _number(v) -> bool:
    return isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v) and v >= 0


def _string(v) -> bool:
    return isinstance(v, str) and "\n" not in v


WRONG = {  # kind -> is this value refused at its field?
    "text": lambda v: not _string(v),
    "text?": lambda v: v is not None and not _string(v),
    "bool": lambda v: not isinstance(v, bool),
    "number": lambda v: not _number(v),
    "number?": lambda v: v is not None and not _number(v),
    "count": lambda v: not (_number(v) and isinstance(v, int)),
    "zero": lambda v: not (v == 0 and type(v) is int),  # the exit status of a cell that did not fail
    "scalar": lambda v: not (v is None or _string(v) or (type(v) is int and abs(v) < 2**63)),
    "texts": lambda v: not (isinstance(v, list) and all(_string(x) for x in v)),
    "listed": lambda v: v != [],  # a list of objects: no pool value but [] is one
    "object?": lambda v: v is not None,  # an object of its own keys: no pool value is one
    "count1?": lambda v: v is not None and not (type(v) is int and v >= 1),
    "count1": lambda v: not (type(v) is int and v >= 1),
    "times": lambda v: not (isinstance(v, dict) and all(_number(x) for x in v.values())),
}
SAME = {"scene", "version", "name", "overrides", "baseline", "varies", "kind"}  # any change is wrong
TOP = {
    "kind": "any", "version": "text", "scene": "text", "varies": "any", "overrides": "texts",
    "reference": "bool", "diff": "bool", "baseline": "text?", "shard": "any", "info": "any",
    "name": "text", "size": "any", "seconds": "number", "cells": "listed",
}  # fmt: skip
CELL = {
    "index": "any", "settings": "any", "failed": "text?", "exit_code": "zero", "seconds": "number?",
    "stats": "object?", "no_reference": "text?", "left_out": "listed", "warnings": "texts",
}  # fmt: skip
STATS = {"rmse_steps": "number", "max_steps": "number", "frac_over_step": "number",
         "coverage_mismatch": "number", "pixels": "count"}  # fmt: skip
INFO = {"backend": "text", "GL_RENDERER": "text", "max_samples": "scalar"}
REQUIRED_INFO = {"backend", "GL_RENDERER"}


def _wrong(kind: str, original, value) -> bool:
    """Is ``value`` refused at its own field? "any": a shape no pool value has but the original
    ([k, n], [w, h], an index, a cell's settings, a configuration's own value)."""
    if kind == "any":
        return value != original or type(value) is not type(original)
    return WRONG[kind](value)


def meta_mutations(meta: dict):
    """(field, a function changing a meta in place), each breaking exactly one field."""

    def put(path: list, value):
        return lambda m: set_in(m, path, value)

    def drop(path: list):
        return lambda m: set_in(m, path, REMOVED)

    def name(path: list) -> str:
        return "meta" + "".join(f"[{p}]" if isinstance(p, int) else f".{p}" for p in path)

    cell = meta["cells"][0]
    places = [([k], kind, meta[k]) for k, kind in TOP.items()]
    places += [(["cells", 0, k], kind, cell[k]) for k, kind in CELL.items()]
    places += [(["cells", 0, "stats", k], kind, cell["stats"][k]) for k, kind in STATS.items()]
    places += [(["info", k], kind, meta["info"][k]) for k, kind in INFO.items()]
    for path, kind, original in places:
        for value in POOL:
            changed = value != original or type(value) is not type(original)
            if _wrong(kind, original, value) or (path[-1] in SAME and len(path) == 1 and changed):
                yield name(path), put(path, value)
        if path[0] != "info" or path[-1] in REQUIRED_INFO:
            yield name(path), drop(path)
    for path in ([], ["cells", 0], ["cells", 0, "stats"]):
        yield name([*path, "surprise"]), put([*path, "surprise"], 1)
    for option in (
        "no equals sign",
        "objects[" + "9" * 30 + "]=a,b",
        "shading.model=a,a",
        "shading.model=[",
        "x=" + "[" * 100,
    ):
        yield "meta.varies[0]", put(["varies", 0], option)  # read again as --vary reads it


def test_every_field_of_a_compare_part_broken_is_one_line_naming_it(here):
    meta, arrays = load(here / PART)
    good = lambda: merge([Path("sheet.part-0-of-2.npz"), Path(PART)])  # noqa: E731
    bounds = Bounded(good)
    tried = 0
    for field, change in meta_mutations(meta):
        broken = json.loads(json.dumps(meta))
        change(broken)
        save(here / PART, broken, arrays)
        bounds.refused(good, PART, field, traced=field.split(".")[-1].split("[")[0] in COUNTS)
        tried += 1
    assert tried > 200, tried  # every field, each with every value wrong for it


def test_a_number_past_float64_or_not_json_is_refused_at_its_field(here):
    meta, arrays = load(here / PART)
    text = json.dumps(meta)
    for literal, got in (
        ("1e400", "got inf"),
        ("-1e400", "got -inf"),
        ("NaN", "got NaN"),
        ("-Infinity", "got -Infinity"),
    ):
        save(
            here / PART,
            re.sub(r'"seconds": [0-9.e-]+', f'"seconds": {literal}', text, count=1).encode(),
            arrays,
        )
        line = refused(lambda: merge([Path(PART)]), PART, "meta.seconds: expected a finite number")
        assert line.endswith(got), line


# -- the arrays and the zip, member by member


def array_mutations(here: Path, part: str):
    """(field, a part file with one member broken), for the 8-bit or the float part."""
    src = here / part
    meta, arrays = load(src)
    h, w = meta["size"][1], meta["size"][0]
    image = arrays["image_0"]
    out = here / part  # overwritten in turn
    yield "image_0", lambda: save(out, meta, {**arrays, "image_0": image.astype(np.float64)})
    yield "image_0", lambda: save(out, meta, {**arrays, "image_0": image[:, :, :2]})
    yield "image_0", lambda: save(out, meta, {**arrays, "image_0": np.ascontiguousarray(image[:-1])})
    yield "image_0", lambda: save(out, meta, {**arrays, "image_0": image.astype(np.int32)})
    yield "image_0", lambda: save(out, meta, {**arrays, "image_0": np.zeros((h, w, 3), ">f4")})
    # headers claiming more than the member holds: 3 TB, and 256 MiB (allocated, it would exceed PEAK)
    yield "image_0", lambda: rezip(src, out, {"image_0.npy": npy((10**6, 10**6, 3), data=bytes(16))})
    yield "image_0", lambda: rezip(src, out, {"image_0.npy": npy((4096, 4096, 4), "<f4", bytes(64))})
    yield "image_0", lambda: rezip(src, out, {"image_0.npy": npy((h, w, 3), data=bytes(h * w * 3 - 1))})
    yield "image_0", lambda: rezip(src, out, {"image_0.npy": npy((h, w, 3), data=bytes(h * w * 3 + 1))})
    yield (
        "image_0",
        lambda: rezip(src, out, {"image_0.npy": npy((h, w, 3), fortran=True, data=bytes(h * w * 3))}),
    )
    yield "image_0", lambda: rezip(src, out, {"image_0.npy": npy((h, -w, 3), data=bytes(16))})
    yield "image_0", lambda: rezip(src, out, {"image_0.npy": b"\x93NUMPY\x01\x00\x08\x00{'a': (}"})
    yield "image_0", lambda: rezip(src, out, {"image_0.npy": b"\x93NUMPY\x01\x00\xff\xff" + b" " * 64})
    yield "image_0", lambda: rezip(src, out, {"image_0.npy": b"\x93NUMPY\x03\x00"})
    yield "image_0", lambda: rezip(src, out, {"image_0.npy": b"not an array"})
    head = b"{'descr': '<f4', 'fortran_order': False, 'shape': (2,), '__class__': print}"
    yield (
        "image_0",
        lambda: rezip(src, out, {"image_0.npy": b"\x93NUMPY\x01\x00" + struct.pack("<H", len(head)) + head}),
    )
    yield "diff_0", lambda: save(out, meta, {**arrays, "diff_0": arrays["diff_0"].astype(np.float32)})
    yield "diff_0", lambda: save(out, meta, {**arrays, "diff_0": -np.ones((h, w), np.float16)})
    yield "diff_0", lambda: save(out, meta, {**arrays, "diff_0": np.full((h, w), np.nan, np.float16)})
    if "reference_0" in arrays:  # a PNG sheet keeps the first column's references: the float part's
        yield (
            "reference_0",
            lambda: save(out, meta, {**arrays, "reference_0": arrays["reference_0"][..., :1]}),
        )
    imageless = {k: v for k, v in arrays.items() if k not in ("image_0", "diff_0")}
    yield "reference_0", lambda: save(out, meta, {**imageless, "reference_0": image})
    yield "image_7", lambda: save(out, meta, {**arrays, "image_7": image})  # a cell the part lacks
    yield "image_01", lambda: save(out, meta, {**arrays, "image_01": image})
    yield "thumbnail", lambda: save(out, meta, {**arrays, "thumbnail": image})
    yield "meta.cells[0]", lambda: save(out, meta, {})  # a cell that did not fail, with no image
    no_diff = {**meta, "diff": False}
    diffless = {k: v for k, v in arrays.items() if not k.startswith("diff_")}
    yield "meta.diff", lambda: save(out, no_diff, diffless)  # not of this comparison (diff differs)

    def both_without_diff() -> None:  # a difference map in a comparison made without --diff
        save(out, no_diff, arrays)
        zero = src.with_name(src.name.replace("part-1", "part-0"))
        save(zero, {**no_diff, "shard": [0, 2], "cells": []}, {})

    yield "diff_0", both_without_diff
    # pickles are never read: an object array, whatever it holds
    yield "not a compare part file", lambda: save(out, meta, {**arrays, "image_0": np.array([None], object)})
    yield "not a compare part file", lambda: rezip(src, out, extra=[("notes.txt", b"x")])
    yield "not a compare part file", lambda: _twice(src, out)
    yield "not a compare part file", lambda: rezip(src, out, {"meta.npy": None})
    yield "meta", lambda: rezip(src, out, {"meta.npy": npy((4,), "<f4", bytes(16))})
    yield "meta", lambda: save(out, b"\xff\xfe not UTF-8", arrays)
    yield "meta", lambda: save(out, json.dumps(meta).encode()[:-1], arrays)  # cut short
    yield "meta", lambda: save(out, b"[1, 2]", arrays)
    twice = json.dumps(meta).replace('"settings": {', '"settings": {"a": 1, "a": 2, ', 1)
    yield 'meta: the key "a" is given twice', lambda: save(out, twice.encode(), arrays)


def _twice(src: Path, out: Path) -> None:
    """A member name twice (zipfile warns, and would read the last)."""
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", UserWarning)
        rezip(src, out, extra=[("image_0.npy", b"x")])


def _damaged(out: Path, how: str) -> None:
    """The zip itself broken: a member's CRC, its compression method, its encryption flag."""
    data = bytearray(out.read_bytes())
    with zipfile.ZipFile(out) as z:
        info = z.getinfo("image_0.npy")
    local = info.header_offset
    if how == "crc":
        start = local + 30 + len(info.filename.encode()) + len(info.extra) + 200
        data[start] ^= 0xFF
    else:  # in every central directory entry: bzip2 (method 12), or the encryption flag
        at = data.find(b"PK\x01\x02")
        while at >= 0:
            if how == "method":
                data[at + 10 : at + 12] = struct.pack("<H", 12)
            else:
                data[at + 8] |= 0x1
            at = data.find(b"PK\x01\x02", at + 4)
    out.write_bytes(bytes(data))


@pytest.mark.parametrize("kind", ["sheet", "floats"])
def test_every_member_broken_is_one_line_naming_it(here, kind):
    part = f"{kind}.part-1-of-2.npz"
    good = lambda: merge([Path(f"{kind}.part-0-of-2.npz"), Path(part)], floats=kind == "floats")  # noqa: E731
    bounds = Bounded(good)
    pristine = {p: p.read_bytes() for p in here.glob(f"{kind}.part-*.npz")}
    tried = 0
    for field, make in array_mutations(here, part):
        make()
        bounds.refused(good, part, field)
        tried += 1
        for p, data in pristine.items():
            p.write_bytes(data)
    for how, field in (("crc", "image_0"), ("method", "image_0"), ("encrypted", "image_0")):
        _damaged(here / part, how)
        bounds.refused(good, part, field)
        (here / part).write_bytes(pristine[here / part])
    assert tried > 30


def test_a_float_image_with_nan_or_inf_is_refused(here):
    meta, arrays = load(here / "floats.part-1-of-2.npz")
    for bad in (np.nan, np.inf, -np.inf):
        image = arrays["image_0"].copy()
        image[3, 4, 1] = bad
        save(here / "floats.part-1-of-2.npz", meta, {**arrays, "image_0": image})
        line = refused(
            lambda: merge([Path("floats.part-0-of-2.npz"), Path("floats.part-1-of-2.npz")]),
            "floats.part-1-of-2.npz",
            "image_0",
        )
        assert "1 of 384 values are NaN or infinite" in line, line


def test_truncated_or_flipped_part_files_are_one_line(here):
    data = (here / PART).read_bytes()
    good = lambda: merge([Path("sheet.part-0-of-2.npz"), Path(PART)])  # noqa: E731
    bounds = Bounded(good)
    for cut_at in range(0, len(data), max(1, len(data) // 40)):
        (here / PART).write_bytes(data[:cut_at])
        bounds.refused(good, PART, "")
    flips = range(0, len(data), max(1, len(data) // 60))
    caught = 0
    for at in flips:
        flipped = bytearray(data)
        flipped[at] ^= 0x5A
        (here / PART).write_bytes(bytes(flipped))
        try:
            good()  # a byte nothing reads (a header's date, a padding space) changes nothing
        except SceneError as exc:
            assert "\n" not in str(exc) and str(exc).startswith(f"{PART}: "), str(exc)
            caught += 1
    assert caught > len(flips) / 2, (caught, len(flips))  # the members' data: each a CRC mismatch


def test_every_bit_of_the_zips_headers_flipped_is_one_line(here):
    """Each byte of every local header and of the directory, flipped in the encryption bits and
    in five others: one line each. (A part's zip dates are the time it was made, so the sparse
    flips above land on other bytes each run; one run set a local header's strong-encryption bit,
    and zipfile's NotImplementedError escaped as an internal error.)"""
    import zipfile

    data = (here / PART).read_bytes()
    with zipfile.ZipFile(here / PART) as z:
        heads = [range(i.header_offset, i.header_offset + 30 + len(i.filename)) for i in z.infolist()]
    places = [at for r in heads for at in r] + list(range(data.find(b"PK\x01\x02"), len(data)))
    for at in places:
        for bits in (0x41, 0x5A):
            flipped = bytearray(data)
            flipped[at] ^= bits
            (here / PART).write_bytes(bytes(flipped))
            try:
                merge([Path("sheet.part-0-of-2.npz"), Path(PART)])
            except SceneError as exc:
                assert "\n" not in str(exc) and str(exc).startswith(f"{PART}: "), str(exc)


# -- across the parts


def test_parts_that_do_not_make_one_comparison(here):
    meta, arrays = load(here / PART)
    parts = [Path("sheet.part-0-of-2.npz"), Path(PART)]
    twin = load(here / "sheet.part-0-of-2.npz")[0]["cells"][0]
    save(here / PART, {**meta, "cells": [twin, *meta["cells"][1:]]}, arrays)
    line = refused(lambda: merge(parts), PART, "meta.cells[0].index")
    assert "is also in sheet.part-0-of-2.npz" in line
    save(here / PART, {**meta, "shard": [1, 10**12]}, arrays)
    line = refused(lambda: merge(parts), PART, "meta.shard")
    assert "a part of 1000000000000, but sheet.part-0-of-2.npz is a part of 2" in line
    save(here / PART, {**meta, "shard": [5, 10**12]}, arrays)
    save(here / "b.npz", {**meta, "shard": [7, 10**12]}, arrays)
    with pytest.raises(
        SceneError, match=r"missing 0, 1, 2, 3, 4, 6, 8, 9, 10, 11, \.\.\. \(999999999998 parts\)$"
    ):
        merge([Path(PART), Path("b.npz")])  # counted no further than the parts given: instant
    save(here / PART, meta, arrays)
    refused(lambda: merge(parts, floats=True), "sheet.part-0-of-2.npz", "8-bit tiles")


def test_mixed_bench_and_compare_parts_are_refused(here):
    (here / "bench.part-0-of-1.json").write_text("{}")
    run = lighthouse("merge", PART, "bench.part-0-of-1.json", "-o", "x.png", cwd=here, memory=MERGE_MEMORY)
    assert run.code == 2 and run.err == [
        "error: bench.part-0-of-1.json: a compare part was given first: merge joins the parts of one "
        "compare --shard (.npz) or of one bench --shard (.json), not both"
    ], run.err


# -- each bound at its value and just past it


def test_part_file_size_at_and_past_the_limit(here):
    with open("huge.npz", "wb") as f:
        f.truncate(MAX_PART_BYTES)  # sparse: a stat, then the last 64 KiB read
    refused(lambda: merge([Path("huge.npz")]), "huge.npz", "not a compare part file: not a zip archive")
    os.truncate("huge.npz", MAX_PART_BYTES + 1)
    refused(
        lambda: merge([Path("huge.npz")]),
        "huge.npz",
        f"cannot read compare part: {MAX_PART_BYTES + 1} bytes, over the limit",
    )


def test_part_json_size_at_and_past_the_limit(here):
    meta, arrays = load(here / PART)
    text = json.dumps(meta).encode()
    save(here / PART, text + b" " * (MAX_PART_JSON_BYTES - len(text)), arrays)
    result, *_ = merge([Path("sheet.part-0-of-2.npz"), Path(PART)])
    assert len(result.cells) == 3
    save(here / PART, text + b" " * (MAX_PART_JSON_BYTES + 1 - len(text)), arrays)
    refused(lambda: merge([Path(PART)]), PART, f"meta: {MAX_PART_JSON_BYTES + 1} bytes, over the limit")


def test_part_json_depth_at_and_past_the_limit(here):
    meta, arrays = load(here / PART)

    def nested(depth: int) -> bytes:  # meta{ cells[ cell{ warnings[ then the rest
        inner = depth - 3
        text = json.dumps({**meta, "cells": [{**meta["cells"][0], "warnings": "HOLE"}]})
        return text.replace('"HOLE"', "[" * inner + "]" * inner).encode()

    save(here / PART, nested(MAX_PART_JSON_DEPTH), arrays)
    line = refused(lambda: merge([Path(PART)]), PART, "meta.cells[0].warnings[0]: expected a string")
    save(here / PART, nested(MAX_PART_JSON_DEPTH + 1), arrays)
    refused(lambda: merge([Path(PART)]), PART, f"meta: JSON nested deeper than {MAX_PART_JSON_DEPTH} levels")
    assert "nested" not in line


def test_part_string_length_at_and_past_the_limit(here):
    meta, arrays = load(here / PART)
    for n in (MAX_PART_TEXT, MAX_PART_TEXT + 1):
        save(here / PART, {**meta, "cells": [{**meta["cells"][0], "warnings": ["x" * n]}]}, arrays)
        if n == MAX_PART_TEXT:
            assert merge([Path("sheet.part-0-of-2.npz"), Path(PART)])[0].cells[(1,)].warnings == ("x" * n,)
        else:
            refused(
                lambda: merge([Path(PART)]), PART, f"meta.cells[0].warnings[0]: a string of {n} characters"
            )


def test_zip_directory_at_and_past_the_limit(here):
    data = bytearray((here / PART).read_bytes())
    end = data.rfind(b"PK\x05\x06")
    cases = (
        (MAX_PART_DIRECTORY_BYTES, "not a zip archive ("),
        (MAX_PART_DIRECTORY_BYTES + 1, "over the limit"),
    )
    for size, words in cases:  # at the limit, past the check: then zipfile finds the claim false
        data[end + 12 : end + 16] = struct.pack("<I", size)
        (here / PART).write_bytes(bytes(data))
        line = refused(lambda: merge([Path(PART)]), PART, "not a compare part file")
        assert words in line, line


def test_the_sheet_budget_at_and_past_the_limit(here):
    """Cells that all failed hold no arrays, so only the budget stands between a claimed size and the
    sheet's memory: 3 cells of w x 1 pixels, 11 bytes each (tile, difference, reference)."""
    per = limits.SHEET_BYTES_PER_PIXEL + limits.DIFF_BYTES_PER_PIXEL + limits.REFERENCE_BYTES_PER_PIXEL
    widest = limits.MAX_SHEET_BYTES // (3 * per)
    for k in range(2):
        meta, _ = load(here / f"sheet.part-{k}-of-2.npz")
        for c in meta["cells"]:
            c.update(failed="broken", exit_code=1, seconds=None, stats=None)
        save(here / f"p{k}.npz", meta, {})
    for width, ok in ((widest, True), (widest + 1, False)):
        for k in range(2):
            meta, _ = load(here / f"p{k}.npz")
            save(here / f"p{k}.npz", {**meta, "size": [width, 1]}, {})
        if ok:
            assert len(merge([Path("p0.npz"), Path("p1.npz")])[0].cells) == 3
        else:
            refused(
                lambda: merge([Path("p0.npz"), Path("p1.npz")]),
                "p0.npz",
                "meta.size: 3 cells need about 4.0 GiB",
            )


# -- bench parts


def bench_parts(folder: Path, count: int = 2) -> list[Path]:
    """A quick suite's parts as bench --shard writes them (write_bench_part), with plausible figures."""
    from lighthouse.benchmark.measure import Measurement
    from lighthouse.benchmark.report import machine
    from lighthouse.benchmark.suite import builtin_suite
    from lighthouse.cli.bench import write_bench_part
    from lighthouse.shards import Shard

    times = {"ramp, 4 steps": 7.5, "branches, 4 steps": 2.8}
    extras = {
        "cel": {"size": 256, "draw_ms": times},
        "outlines": {"size": 256, "draw_ms": {"none": 4.5, "hull": 7.6}},
        "lights": {
            "size": 256,
            "draw_ms": {"1": 15.6, "16": 60.4},
            "screen_draw_ms": {"1": 11.3, "16": 12.5},
        },
    }
    suite = builtin_suite(quick=True)
    paths = []
    for k in range(count):
        rows = [
            {
                **c.as_dict(),
                **vars(Measurement(80, 1.0, 0.5, 0.4, 0.6, 1.0, 0.1, 0.7, 4.1, 0.3, 0.0)),
                "rank": r,
            }
            for r, c in enumerate(suite)
            if r % count == k
        ]
        meta = machine({"backend": "egl", "GL_RENDERER": "llvmpipe", "GL_VERSION": "4.5"})
        paths.append(
            write_bench_part(folder, Shard(k, count, "--shard"), True, meta, rows, extras if k == 0 else None)
        )
    return paths


def test_bench_part_size_at_and_past_the_limit(here):
    from lighthouse.benchmark.parts import merge_bench

    zero, one = bench_parts(here)
    text = zero.read_text()
    zero.write_text(text.ljust(MAX_PART_JSON_BYTES))  # a regular file of exactly the limit: read
    assert len(merge_bench([zero, one])[0]) == 18
    zero.write_text(text.ljust(MAX_PART_JSON_BYTES + 1))
    line = refused(lambda: merge_bench([zero, one]), str(zero), "cannot read bench part: ")
    assert f"{MAX_PART_JSON_BYTES + 1} bytes, over the limit of {MAX_PART_JSON_BYTES}" in line, line


BENCH_TOP = {"kind": "any", "version": "text", "shard": "any", "quick": "bool", "meta": "any",
             "rows": "any", "extras": "any"}  # fmt: skip
ROW = {"model": "any", "precision": "any", "light": "any", "mesh": "any", "detail": "any", "size": "any",
       "triangles": "count", "compile_ms": "number", "draw_ms": "number", "draw_p10_ms": "number",
       "draw_p90_ms": "number", "frame_ms": "number", "gpu_ms": "number", "rmse_steps": "number?",
       "max_steps": "number?", "frac_over_step": "number?", "coverage_mismatch": "number?", "rank": "any"}  # fmt: skip
MACHINE = {"lighthouse": "text?", "python": "text?", "platform": "text?", "cpu_count": "count1?",
           "backend": "text?", "renderer": "text?", "gl_version": "text?"}  # fmt: skip
EXTRA = {("cel", "size"): "count1", ("cel", "draw_ms"): "times", ("lights", "screen_draw_ms"): "times"}


def test_every_field_of_a_bench_part_broken_is_one_line_naming_it(here):
    from lighthouse.benchmark.parts import merge_bench

    zero, one = bench_parts(here)
    doc = json.loads(zero.read_text())
    good = lambda: merge_bench([one, zero])  # noqa: E731 - the broken part second, as the odd one
    assert [r["rank"] for r in doc["rows"]] == list(range(0, 18, 2)) and len(good()[0]) == 18
    bounds = Bounded(good)
    places = [([k], kind, doc[k]) for k, kind in BENCH_TOP.items()]
    places += [(["rows", 1, k], kind, doc["rows"][1][k]) for k, kind in ROW.items()]
    places += [(["meta", k], kind, doc["meta"][k]) for k, kind in MACHINE.items()]
    places += [(["extras", *p], kind, doc["extras"][p[0]][p[1]]) for p, kind in EXTRA.items()]
    places += [([*p, "surprise"], "new", None) for p in ([], ["rows", 1], ["meta"], ["extras"])]
    tried = 0
    for path, kind, original in places:
        field = "".join(f"[{p}]" if isinstance(p, int) else f".{p}" for p in path).lstrip(".")
        if kind == "new":  # a key the part does not have
            values = [1]
        else:
            values = [v for v in POOL if _wrong(kind, original, v) or (path == ["version"] and v != original)]
            values.append(REMOVED)
        for value in values:
            broken = json.loads(json.dumps(doc))
            set_in(broken, path, value)
            zero.write_text(json.dumps(broken))
            bounds.refused(good, str(zero), field, traced=path[-1] in COUNTS)
            tried += 1
    assert tried > 150, tried


def test_the_issue_cases_through_the_cli(here):
    """Each case the issue found, a real file, through ``python -m lighthouse merge`` under
    MERGE_MEMORY: exit 2, one line naming the file and the field, no traceback, in time."""
    baseline = []
    for _ in range(2):
        run = lighthouse(
            "merge", "sheet.part-0-of-2.npz", PART, "-o", "good.png", cwd=here, memory=MERGE_MEMORY
        )
        assert run.code == 0 and run.out == ["good.png"], run.err
        baseline.append(run.seconds)
    meta, arrays = load(here / PART)
    floats_meta, floats_arrays = load(here / "floats.part-1-of-2.npz")
    nan = floats_arrays["image_0"].copy()
    nan[0, 0, 0] = np.nan
    bench_parts(here)
    deep = json.loads((here / "bench.part-1-of-2.json").read_text())
    deep_text = json.dumps(deep)[:-1] + ', "x": ' + "[" * 100_000 + "]" * 100_000 + "}"
    cells_without_cells = {k: v for k, v in meta.items() if k != "cells"}
    # At the JSON bound, the document that costs the parser most: 2.4 million objects (540 MB, 3.8 s).
    head = json.dumps({k: v for k, v in deep.items() if k != "rows"})[:-1] + ', "rows": ['
    count = (MAX_PART_JSON_BYTES - len(head) - 2) // len('{"":0},')
    widest = (head + '{"":0},' * count)[:-1] + "]}"
    cases = {  # name: (how it is made, the parts given, the start of its one line)
        "fifo": (lambda: os.mkfifo("fifo.npz"), ["fifo.npz"], "fifo.npz: cannot read compare part: it is a FIFO"),
        "no cells": (lambda: save(here / "c.npz", cells_without_cells, arrays), ["c.npz"], "c.npz: meta.cells: missing"),
        "cells [5]": (lambda: save(here / "c.npz", {**meta, "cells": [5]}, arrays), ["c.npz"], "c.npz: meta.cells[0]: expected an object"),
        'shard "ab"': (lambda: save(here / "c.npz", {**meta, "shard": "ab"}, arrays), ["c.npz"], 'c.npz: meta.shard: expected [k, n] with 0 <= k < n, got "ab"'),
        'seconds "fast"': (lambda: save(here / "c.npz", {**meta, "seconds": "fast"}, arrays), ["c.npz"], 'c.npz: meta.seconds: expected a finite number of at least 0, got "fast"'),
        "shard [0, 1e12]": (lambda: save(here / "c.npz", json.dumps(meta).replace('"shard": [1, 2]', '"shard": [0, 1e12]').encode(), arrays), ["c.npz"], "c.npz: meta.shard: expected [k, n] with 0 <= k < n, got [0, 1000000000000.0]"),
        "header (1e6, 1e6, 3)": (lambda: rezip(here / PART, here / "c.npz", {"image_0.npy": npy((10**6, 10**6, 3), data=bytes(16))}), ["c.npz"], "c.npz: image_0: its header claims 3000000000000 bytes of data"),
        "zip of zeros": (lambda: (here / "c.npz").write_bytes(bytes(4096)), ["c.npz"], "c.npz: not a compare part file: not a zip archive"),
        "widest bench part": (lambda: (here / "b.json").write_text(widest.ljust(MAX_PART_JSON_BYTES)), ["b.json"], 'b.json: rows[0]."": not a key of this part'),
        "nested bench part": (lambda: (here / "b.json").write_text(deep_text), ["b.json"], "b.json: JSON nested deeper than 32 levels"),
        "no image": (lambda: save(here / "c.npz", meta, {}), ["c.npz"], "c.npz: meta.cells[0]: no image_0 array for a cell that did not fail"),
        "nan image": (lambda: save(here / "c.npz", floats_meta, {**floats_arrays, "image_0": nan}), ["floats.part-0-of-2.npz", "c.npz"], "c.npz: image_0: 1 of 384 values are NaN or infinite"),
    }  # fmt: skip
    for name, (make, given, start) in cases.items():
        for p in ("c.npz", "b.json"):
            Path(p).unlink(missing_ok=True)
        make()
        out = "merged" if given[0].endswith(".json") else "merged.png"
        run = lighthouse("merge", *given, "-o", out, cwd=here, memory=MERGE_MEMORY)
        assert run.code == 2 and len(run.err) == 1 and run.out == [], (name, run.err)
        assert run.err[0].startswith(f"error: {start}"), (name, run.err[0])
        assert run.seconds < TIME_FACTOR * max(baseline), (name, run.seconds, baseline)
        assert not Path(out).exists(), name
