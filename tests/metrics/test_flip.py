"""NVIDIA's FLIP beside RMSE (lighthouse/metrics.py flip_mean; compare --flip, bench --flip): the
package's own LDR-FLIP of the images as a PNG shows them, averaged over the compared pixels only;
carried into compare's table, merge's parts and bench's rows and chart; and one clear line where a
plain install has no flip-evaluator."""

from __future__ import annotations

import json
import sys
from pathlib import Path

import numpy as np
import pytest

import lighthouse
from lighthouse.errors import SceneError
from lighthouse.metrics import FLIP_MISSING, error_stats, flip_mean
from lighthouse.output.encode import linear_to_srgb
from tests.helpers import run_cli

ROOT = Path(__file__).parents[2]
SPHERE = ROOT / "scenes" / "reference_sphere.yaml"
SMALL = ["render.size=[48, 40]", "objects[0].detail=8"]


def images(seed=3, h=40, w=48):
    rng = np.random.default_rng(seed)
    a = np.concatenate([rng.uniform(0.05, 0.9, (h, w, 3)), np.ones((h, w, 1))], axis=-1)
    return a, a.copy()


def test_flip_is_the_packages_mean_of_the_srgb_images():
    """Over every pixel, flip_mean is flip_evaluator's own mean of the sRGB-encoded, clipped
    images (to float32 rounding): lighthouse adds the encoding and the mask, no formula of its own."""
    import flip_evaluator

    ref, test = images()
    test[..., :3] = np.clip(test[..., :3] * 1.15 + 0.02, 0, 2)  # some pixels past white: clipped as a PNG
    want = flip_evaluator.evaluate(
        linear_to_srgb(np.clip(ref[..., :3], 0, 1)).astype(np.float32),
        linear_to_srgb(np.clip(test[..., :3], 0, 1)).astype(np.float32),
        "LDR",
    )[1]
    got = flip_mean(test, ref, np.ones(ref.shape[:2], bool))
    assert want > 0.02
    assert got == pytest.approx(want, rel=1e-5)


def test_flip_counts_the_compared_pixels_alone():
    """Identical images: 0. A difference outside the mask: still 0 (the test image takes the
    reference's pixels there). The same difference inside: more than 0, and a larger one more."""
    ref, test = images()
    mask = np.zeros(ref.shape[:2], bool)
    mask[10:30, 10:30] = True
    assert flip_mean(test, ref, mask) == 0.0
    test[:5, :5, :3] = 1.0 - test[:5, :5, :3]  # outside the mask
    assert flip_mean(test, ref, mask) == 0.0
    small, large = test.copy(), test.copy()
    small[15:25, 15:25, :3] *= 0.9
    large[15:25, 15:25, :3] *= 0.5
    a, b = flip_mean(small, ref, mask), flip_mean(large, ref, mask)
    assert 0.0 < a < b <= 1.0
    # error_stats gives it over its own pixels (both covered, less the silhouette ring)
    stats = error_stats(large, ref, mask, mask, flip=True)
    assert stats.flip is not None and stats.flip > 0 and error_stats(large, ref, mask, mask).flip is None


def test_compare_reports_each_cells_flip(session, tmp_path):
    """compare with reference and flip: each cell's error has its FLIP beside its RMSE, the finer
    sphere the smaller (measured 0.251 at detail 4 against 0.047 at 16 on 48x40, flat shading;
    RMSE 22.9 and 8.6 steps)."""
    sheet = lighthouse.compare(
        SPHERE,
        {"objects[0].detail": [4, 16], "shading.precision": ["face"]},
        reference=True,
        flip=True,
        set=SMALL[:1],
        session=lighthouse.Session(),
    )
    errors = [c["error"] for c in sheet.table["cells"]]
    flips = [e["flip"] for e in errors]
    assert all(isinstance(f, float) and 0 < f < 1 for f in flips), errors
    assert flips[0] > flips[1]
    plain = lighthouse.compare(SPHERE, ["objects[0].detail=4"], reference=True, set=SMALL)
    assert plain.table["cells"][0]["error"]["flip"] is None


def test_compare_flip_through_the_cli_and_its_parts(session, tmp_path):
    """--flip in the command's JSON table, and in a part that merge joins (the part's schema
    takes the new field)."""
    out = tmp_path / "s.png"
    args = ["compare", str(SPHERE), "--vary", "objects[0].detail=4,8", "--reference", "analytic", "--flip"]
    sets = [a for s in SMALL for a in ("--set", s)]
    assert run_cli(*args, *sets, "-o", str(out), "--json") == 0
    table = json.loads(out.with_suffix(".json").read_text())
    assert all(0 < c["error"]["flip"] < 1 for c in table["cells"])
    for k in range(2):
        assert run_cli(*args, *sets, "-o", str(out), "--shard", f"{k}/2") == 0
    parts = sorted(tmp_path.glob("s.part-*-of-2.npz"))
    assert run_cli("merge", *map(str, parts), "-o", str(tmp_path / "merged.png"), "--json") == 0
    merged = json.loads((tmp_path / "merged.json").read_text())
    assert [c["error"]["flip"] for c in merged["cells"]] == [c["error"]["flip"] for c in table["cells"]]


def test_flip_needs_the_reference(capsys):
    code = run_cli("compare", str(SPHERE), "--vary", "objects[0].detail=4,8", "--flip", "--set", SMALL[0])
    err = capsys.readouterr().err.strip().splitlines()
    assert code == 2 and len(err) == 1 and "--flip" in err[0] and "--reference analytic" in err[0]


def test_a_plain_install_without_flip_says_so_in_one_line(monkeypatch, capsys, tmp_path):
    """No flip-evaluator (a plain install, no extras): compare --flip and bench --flip fail before
    rendering, in one line naming the extra to install."""
    monkeypatch.setitem(sys.modules, "flip_evaluator", None)  # import raises ImportError
    with pytest.raises(SceneError, match="flip-evaluator"):
        lighthouse.compare(SPHERE, ["objects[0].detail=4"], reference=True, flip=True)
    code = run_cli("bench", str(SPHERE), "--flip", "-o", str(tmp_path / "b"))
    err = capsys.readouterr().err.strip().splitlines()
    assert code == 2 and err == [f"error: {FLIP_MISSING}"]
    assert not (tmp_path / "b").exists()


def test_bench_rows_carry_flip_and_chart_it(session, tmp_path):
    """bench --flip on a scene: every analytic row has its FLIP, and bench_flip.png charts it."""
    scene = tmp_path / "ball.yaml"
    scene.write_text(SPHERE.read_text().replace("size: [512, 512]", "size: [48, 40]"))
    run = lighthouse.bench([str(scene)], quick=True, frames=1, flip=True)
    rows = [r for r in run.rows if r["rmse_steps"] is not None]
    assert rows and all(0 < r["flip"] < 1 for r in rows)
    paths = lighthouse.Bench(run.rows, {}, run.machine).write(tmp_path / "out")
    assert tmp_path / "out" / "bench_flip.png" in paths
