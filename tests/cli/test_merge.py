"""compare --shard K/N and lighthouse merge (lighthouse/jobs/sweep_parts.py, issue #13): the parts
of an array job's comparison join into the sheet and table one compare makes; a part missing,
given twice or of another comparison is an error naming it."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from lighthouse.errors import SceneError
from lighthouse.jobs.sweep_parts import merge
from tests.helpers import run_cli

SPHERE = Path(__file__).parents[2] / "scenes" / "reference_sphere.yaml"
VARY = ["--vary", "shading.model=lambert,phong,blinn-phong", "--vary", "shading.precision=face,fragment"]


def compare(tmp_path: Path, *extra: str, out: str = "sheet.png") -> Path:
    path = tmp_path / out
    assert run_cli("compare", str(SPHERE), *VARY, "--size", "40x40", *extra, "-o", str(path)) == 0
    return path


def table(path: Path) -> list:
    return [{k: v for k, v in c.items() if k != "render_s"} for c in json.loads(path.read_text())["cells"]]


@pytest.mark.parametrize(
    "asked",
    [("--reference", "analytic", "--diff"), ("--diff", "--baseline", "shading.precision=face")],
    ids=["reference", "baseline"],
)
def test_the_parts_merge_into_the_sheet_one_compare_makes(tmp_path, asked):
    for k in range(4):
        compare(tmp_path, *asked, "--shard", f"{k}/4")
    parts = [str(tmp_path / f"sheet.part-{k}-of-4.npz") for k in (2, 0, 3, 1)]  # any order
    assert run_cli("merge", *parts, "-o", str(tmp_path / "merged.png"), "--json") == 0
    whole = compare(tmp_path, *asked, "--json", out="whole.png")
    assert table(tmp_path / "merged.json") == table(whole.with_suffix(".json"))
    with Image.open(tmp_path / "merged.png") as a, Image.open(whole) as b:
        assert a.size == b.size
        differ = (np.asarray(a) != np.asarray(b)).any(axis=-1).mean()
        assert differ < 0.005  # only the times printed under the cells and in the footer


def test_a_part_missing_twice_or_foreign_is_an_error(tmp_path):
    for k in range(3):
        compare(tmp_path, "--shard", f"{k}/3")
    part = lambda k: tmp_path / f"sheet.part-{k}-of-3.npz"  # noqa: E731
    with pytest.raises(SceneError, match="missing 2"):
        merge([part(0), part(1)])
    with pytest.raises(SceneError, match="given twice 1"):
        merge([part(0), part(1), part(1)])
    other = tmp_path / "other"
    other.mkdir()
    assert run_cli("compare", str(SPHERE), "--vary", "shading.model=lambert,phong", "--size", "40x40", "--shard", "0/3", "-o", str(other / "sheet.png")) == 0
    with pytest.raises(SceneError, match="another comparison"):
        merge([part(0), part(1), other / "sheet.part-0-of-3.npz"])
    foreign = tmp_path / "x.npz"
    np.savez(foreign, a=np.zeros(3))
    with pytest.raises(SceneError, match="not a compare part file"):
        merge([foreign])
    pickled = tmp_path / "p.npz"
    np.savez(pickled, meta=np.array([object()], dtype=object))
    with pytest.raises(SceneError, match="not a compare part file"):
        merge([pickled])  # a part is read without pickles: outside input
    assert run_cli("merge", str(part(0)), "-o", str(tmp_path / "m.png")) == 2
