"""A hypothesis pass over the structure of compare and bench parts (issue #22), with a fixed budget
and derandomized (the same examples every run, none stored between runs): random JSON put at random
places of a real part's document (or a key taken away, or one added, with the schema's own key
names), and random arrays as a part's members. Whatever it draws, the merge ends in one SceneError
line naming the part, or in a result that the sheet (or the bench's tables and chart) draws without
an error: what passes the checks is safe to use, not merely what fails them."""

from __future__ import annotations

import contextlib
import copy
import io
import json
from dataclasses import fields
from pathlib import Path

import numpy as np
import pytest
from hypothesis import HealthCheck, event, given, settings
from hypothesis import strategies as st

from lighthouse.errors import SceneError
from lighthouse.metrics import ErrorStats
from lighthouse.scene.vary import LeftOut
from tests.hostile.test_merge_parts import bench_parts, load, made, save  # noqa: F401 - made: a fixture

BUDGET = settings(
    deadline=None,
    derandomize=True,
    database=None,
    suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large],
)


def _keys(doc) -> set[str]:
    if isinstance(doc, dict):
        return set(doc) | {k for v in doc.values() for k in _keys(v)}
    if isinstance(doc, list):
        return {k for v in doc for k in _keys(v)}
    return set()


def _places(doc, path=()) -> list[tuple]:
    """Every place in ``doc``, the root included, in a fixed order."""
    found = [path]
    if isinstance(doc, dict):
        for k, v in doc.items():
            found += _places(v, (*path, k))
    elif isinstance(doc, list):
        for i, v in enumerate(doc):
            found += _places(v, (*path, i))
    return found


def _scalars(doc) -> list:
    """The document's own leaves: right types in wrong places, wrong values in right places."""
    leaves = []
    for place in _places(doc):
        value = doc
        for step in place:
            value = value[step]
        if not isinstance(value, (dict, list)):
            leaves.append(value)
    return sorted(set(map(json.dumps, leaves)))


def trees(doc, names: set[str]):
    keys = st.sampled_from(sorted(names | {"x", ""}))
    scalars = st.one_of(
        st.none(),
        st.booleans(),
        st.integers(-(2**70), 2**70),
        st.floats(allow_nan=True, allow_infinity=True),
        st.text(max_size=6),
        st.sampled_from(_scalars(doc)).map(json.loads),
        st.sampled_from(["[0, 2]", "[1, 2]", "[12, 8]", "[0]", "[1, 1]"]).map(json.loads),  # fresh lists
    )
    return st.recursive(
        scalars,
        lambda inner: st.lists(inner, max_size=4) | st.dictionaries(keys, inner, max_size=4),
        max_leaves=12,
    )


def _alike(value):
    if isinstance(value, bool):
        return st.booleans()
    if isinstance(value, int):
        return st.integers(0, 2**40)
    if isinstance(value, float):
        return st.floats(0, 1e300)
    if isinstance(value, str):
        return st.text(max_size=40)
    return st.just(json.dumps(value)).map(json.loads)  # a copy: the document is changed in place


@st.composite
def broken(draw, doc: dict, names: set[str]):
    """``doc`` changed in one to three places: a value replaced, a key or item removed, a key added."""
    doc = copy.deepcopy(doc)
    values = trees(doc, names)
    for _ in range(draw(st.integers(1, 3))):
        place = draw(st.sampled_from(_places(doc)))
        if not place:
            continue
        parent = doc
        for step in place[:-1]:
            parent = parent[step]
        how = draw(st.sampled_from(["replace", "alike", "remove", "add"]))
        if how == "replace":
            parent[place[-1]] = draw(values)
        elif how == "alike":  # a value of the same type: what passes the checks must draw
            parent[place[-1]] = draw(_alike(parent[place[-1]]))
        elif how == "remove":
            del parent[place[-1]]
        elif isinstance(parent, dict):
            parent[draw(st.sampled_from(sorted(names | {"x"})))] = draw(values)
        else:
            parent.append(draw(values))
    return doc


@pytest.fixture(scope="module")
def compare_parts(made) -> tuple[Path, dict, dict]:  # noqa: F811 - the fixture imported above
    meta, arrays = load(made / "sheet.part-1-of-2.npz")
    return made, meta, arrays


def one_line_naming(exc: SceneError, path: Path) -> None:
    line = str(exc)
    assert "\n" not in line and line.startswith((f"{path}: ", "merge: ")), line
    event(
        "refused at " + line.removeprefix(f"{path}: ").split(":")[0].split("[")[0]
    )  # --hypothesis-show-statistics


def drawn_without_error(result, floats: bool) -> None:
    """The merged comparison as compare would publish it: the sheet drawn and its table written."""
    from lighthouse.jobs.comparison import sweep_sheet
    from lighthouse.output.sheet import draw_image, float_grid, layout

    event("merged")
    sweep, info, scene, reference = result
    sheet, table = sweep_sheet(sweep, info, scene, reference)
    lay = layout(sheet)
    image = float_grid(sheet, lay) if floats else np.asarray(draw_image(sheet, lay))
    assert image.size > 0 and np.isfinite(image).all()
    for cell in table["cells"]:  # each failed cell is one error line
        assert "\n" not in f"cell {cell['label']}: {cell['failed']}"
    json.dumps(table)


@settings(BUDGET, max_examples=150)
@given(data=st.data())
def test_random_structure_in_a_compare_parts_document(compare_parts, data):
    from lighthouse.jobs.sweep_parts import merge

    folder, meta, arrays = compare_parts
    names = _keys(meta) | {f.name for f in fields(ErrorStats)} | {f.name for f in fields(LeftOut)}
    doc = data.draw(broken(meta, names))
    target = folder / "fuzz.part-1-of-2.npz"
    save(target, json.dumps(doc).encode(), arrays)
    try:
        result = merge([folder / "sheet.part-0-of-2.npz", target])
    except SceneError as exc:
        one_line_naming(exc, target)
    else:
        drawn_without_error(result, floats=False)


ARRAY_NAMES = ["image_0", "diff_0", "reference_0", "image_1", "diff_1", "image_9", "x"]
DTYPES = ["|u1", "<f2", "<f4", "<f8", ">f4", "<i4", "|b1", "<c8"]


@st.composite
def members(draw, arrays: dict) -> dict:
    """The part's arrays, some kept, some replaced by arrays of random shape, dtype and values."""
    out = {k: v for k, v in arrays.items() if draw(st.booleans())}
    for name in draw(st.lists(st.sampled_from(ARRAY_NAMES), max_size=3, unique=True)):
        shape = tuple(draw(st.lists(st.sampled_from([0, 1, 3, 4, 8, 12]), max_size=4)))
        fill = draw(st.sampled_from([0, 1, 255, -1, 0.5, np.nan, np.inf]))
        with np.errstate(invalid="ignore", over="ignore"):
            out[name] = np.full(shape, fill).astype(draw(st.sampled_from(DTYPES)))
    return out


@settings(BUDGET, max_examples=100)
@given(data=st.data())
@pytest.mark.parametrize("kind", ["sheet", "floats"])
def test_random_arrays_in_a_compare_part(made, kind, data):  # noqa: F811 - the fixture imported above
    from lighthouse.jobs.sweep_parts import merge

    meta, arrays = load(made / f"{kind}.part-1-of-2.npz")
    target = made / f"fuzz-{kind}.part-1-of-2.npz"
    save(target, meta, data.draw(members(arrays)))
    floats = kind == "floats"
    try:
        result = merge([made / f"{kind}.part-0-of-2.npz", target], floats=floats)
    except SceneError as exc:
        one_line_naming(exc, target)
    else:
        drawn_without_error(result, floats)


@pytest.fixture(scope="module")
def bench_folder(tmp_path_factory) -> tuple[Path, Path, dict]:
    folder = tmp_path_factory.mktemp("bench")
    zero, one = bench_parts(folder)
    return one, zero, json.loads(zero.read_text())


@settings(BUDGET, max_examples=40)  # a merged example draws the chart: matplotlib, about a second
@given(data=st.data())
def test_random_structure_in_a_bench_part(bench_folder, data):
    from lighthouse.benchmark.parts import merge_bench
    from lighthouse.cli.bench import publish_bench

    one, zero, doc = bench_folder
    target = zero.with_name("fuzz.json")
    target.write_text(json.dumps(data.draw(broken(doc, _keys(doc)))))
    try:
        rows, more, machine = merge_bench([one, target])
    except SceneError as exc:
        one_line_naming(exc, target)
    else:  # the tables, the chart and the summary lines, as bench writes them
        event("merged")
        out = zero.parent / "merged"
        with contextlib.redirect_stdout(io.StringIO()), contextlib.redirect_stderr(io.StringIO()) as err:
            publish_bench(rows, more, machine, out)
        assert (out / "bench.csv").is_file() and "lights: forward" in err.getvalue()
