"""lighthouse bench: its outputs, the Pareto front, and detail: auto's choices measured against
the exact reference."""

from __future__ import annotations

import csv
import json

import pytest

from lighthouse.benchmark.report import pareto
from lighthouse.benchmark.suite import builtin_suite
from lighthouse.cli import main
from lighthouse.exact.scene import reference_image
from lighthouse.metrics import error_stats
from lighthouse.scene import resolve, scene_from_text
from lighthouse.scene.auto_detail import TABLE_PATH, table


def test_pareto_front_keeps_only_unbeaten_rows():
    rows = [
        {"draw_ms": t, "rmse_steps": e, "id": i}
        for i, (t, e) in enumerate([(1, 10), (2, 5), (3, 7), (4, 1), (5, 1), (0.5, 20), (6, 0.5)])
    ]
    assert [r["id"] for r in pareto(rows)] == [5, 0, 1, 3, 6]


def test_quick_bench_writes_csv_json_and_chart(tmp_path):
    try:
        main(["bench", "--quick", "--frames", "2", "-o", str(tmp_path)])
    except SystemExit as exc:
        assert exc.code == 0
    data = json.loads((tmp_path / "bench.json").read_text())
    rows = data["rows"]
    assert len(rows) == len(builtin_suite(quick=True))
    assert data["machine"]["renderer"] and data["machine"]["lighthouse"]
    with open(tmp_path / "bench.csv") as f:
        table_rows = list(csv.DictReader(f))
    assert len(table_rows) == len(rows) and "renderer" in table_rows[0] and "rmse_steps" in table_rows[0]
    assert (tmp_path / "bench.png").read_bytes()[:4] == b"\x89PNG"
    for model in ("lambert", "blinn-phong"):
        frag = sorted(
            (r for r in rows if r["model"] == model and r["precision"] == "fragment"),
            key=lambda r: r["detail"],
        )
        assert frag[0]["rmse_steps"] > frag[-1]["rmse_steps"]  # finer tessellation, smaller error
        assert all(r["draw_ms"] > 0 and r["frame_ms"] >= r["draw_ms"] * 0.5 for r in frag)
    assert set(data["extras"]["cel"]["draw_ms"]) == {
        "ramp, 4 steps",
        "branches, 4 steps",
        "ramp, 16 steps",
        "branches, 16 steps",
    }
    assert set(data["extras"]["outlines"]["draw_ms"]) == {"none", "hull", "wireframe", "sobel", "canny"}
    for key in ("draw_ms", "screen_draw_ms"):  # forward, and screen space's tiles
        lights = data["extras"]["lights"][key]
        assert list(lights) == ["1", "16", "256"] and all(v > 0 for v in lights.values())


def need_detail_table() -> None:
    """detail: auto's tests need the measured table: a missing or unreadable one fails them."""
    if table() is None:
        pytest.fail(
            f"no readable detail table at {TABLE_PATH}: run lighthouse bench --detail-table", pytrace=False
        )


AUTO = """
camera: {{position: [0, 0, {distance}]}}
lights: [{{type: point, position: [2, 2, 3]}}]
objects: [{{mesh: {mesh}, detail: auto, auto_tolerance: {tol}, material: {{color: [0.8, 0.3, 0.2], shininess: 32}}}}]
shading: {{model: blinn-phong, precision: {precision}}}
render: {{size: [{size}, {size}], background: [0, 0, 0, 0]}}
"""


@pytest.mark.parametrize("mesh", ["icosphere", "sphere"])
@pytest.mark.parametrize("precision", ["vertex", "fragment"])
def test_auto_detail_meets_its_tolerance(session, mesh, precision):
    need_detail_table()
    for size, distance in ((128, 3.5), (512, 3.5), (512, 12)):
        scene = resolve(
            scene_from_text(
                AUTO.format(distance=distance, size=size, precision=precision, tol=1.0, mesh=mesh)
            )
        )
        choice = scene.nodes[0].auto
        img = session.render(scene)
        ref = reference_image(scene)
        measured = error_stats(img, ref.rgba, session.frame.coverage > 0, ref.mask).rmse_steps
        # The table's buckets are conservative (the next larger size and exponent): within the
        # tolerance (measured at most 0.72), and at most 1.5x what the table expected (measured 1.36x:
        # auto_detail.MARGIN's reason).
        assert "no tessellation" not in choice.note
        assert measured <= 1.0 and measured <= 1.5 * choice.expected_rmse, (size, distance, choice, measured)


def test_auto_detail_is_lower_for_smaller_objects_on_screen():
    need_detail_table()
    details = []
    for distance in (3.5, 8, 20):
        scene = resolve(
            scene_from_text(
                AUTO.format(distance=distance, size=512, precision="fragment", tol=1.0, mesh="icosphere")
            )
        )
        details.append(scene.nodes[0].auto.detail)
    assert details == sorted(details, reverse=True) and details[0] > details[-1]
    tight = resolve(
        scene_from_text(AUTO.format(distance=3.5, size=512, precision="fragment", tol=0.1, mesh="icosphere"))
    )
    assert tight.nodes[0].auto.detail >= details[0]  # a tighter tolerance never picks less


def test_explain_names_the_choice_and_what_was_not_compiled(capsys, tmp_path):
    (tmp_path / "s.yaml").write_text(
        AUTO.format(distance=3.5, size=64, precision="fragment", tol=1.0, mesh="icosphere")
    )
    try:
        main(["render", str(tmp_path / "s.yaml"), "-o", str(tmp_path / "x.png"), "--explain"])
    except SystemExit as exc:
        assert exc.code == 0
    out = capsys.readouterr().out
    if table() is not None:
        assert "detail auto -> " in out and "expected RMSE" in out
    assert (
        "programs (1):" in out
        and "not compiled: models lambert" in out
        and "light types directional, spot" in out
    )


def test_bench_over_a_scene_sweeps_its_methods(tmp_path):
    scene = tmp_path / "s.yaml"
    scene.write_text(
        AUTO.format(distance=3.5, size=64, precision="fragment", tol=1.0, mesh="sphere").replace(
            "detail: auto, ", "detail: 8, "
        )
    )
    try:
        main(["bench", str(scene), "--quick", "--frames", "1", "-o", str(tmp_path / "out")])
    except SystemExit as exc:
        assert exc.code == 0
    rows = json.loads((tmp_path / "out" / "bench.json").read_text())["rows"]
    assert {r["precision"] for r in rows} == {"face", "vertex", "fragment"}
    assert {r["detail"] for r in rows} == {6, 12, 24, 48, 96}  # the scene's sphere, tessellated anew
    assert all(r["model"] == "blinn-phong" and r["rmse_steps"] is not None for r in rows)
    frag = sorted((r for r in rows if r["precision"] == "fragment"), key=lambda r: r["detail"])
    assert frag[0]["rmse_steps"] > frag[-1]["rmse_steps"]


def test_bench_jobs_measure_the_same_errors_in_worker_processes(session):
    """bench --jobs: the built-in suite's configurations shared by worker processes give the same
    rows (in order) and the same errors as one process; only the times differ."""
    from lighthouse.benchmark.measure import Measurer
    from lighthouse.cli.bench import _measure_config
    from lighthouse.jobs.batch import in_workers

    configs = builtin_suite(quick=True)[:4]
    serial = Measurer(session, 1)
    alone = [
        {**c.as_dict(), **vars(serial.measure_text(c.scene_text(), f"{c.model}/{c.light}/{c.size}"))}
        for c in configs
    ]
    rows: list = []
    in_workers(2, _measure_config, [(c, 1, False) for c in configs], None, None, rows.append)
    assert [r["model"] for r in rows] == [r["model"] for r in alone]
    for a, b in zip(alone, rows, strict=True):
        assert a["rmse_steps"] == pytest.approx(b["rmse_steps"], abs=1e-9) and a["triangles"] == b["triangles"]
        assert b["draw_ms"] > 0


def test_bench_parts_merge_into_one_runs_tables(tmp_path, capsys):
    """bench --shard K/N measures its part of the suite (the extras in part 0); lighthouse merge
    joins every part once into the tables and chart of one run, in the suite's order."""
    for k in (1, 0):
        main_ok(["bench", "--quick", "--frames", "1", "--shard", f"{k}/2", "-o", str(tmp_path / "parts")])
    parts = sorted(str(p) for p in (tmp_path / "parts").glob("bench.part-*-of-2.json"))
    assert len(parts) == 2
    main_ok(["merge", *parts, "-o", str(tmp_path / "merged")])
    with open(tmp_path / "merged" / "bench.csv") as f:
        rows = list(csv.DictReader(f))
    suite = builtin_suite(quick=True)
    assert [(r["model"], r["precision"], int(r["detail"])) for r in rows] == [
        (c.model, c.precision, c.detail) for c in suite
    ]
    assert all(float(r["rmse_steps"]) >= 0 for r in rows)
    data = json.loads((tmp_path / "merged" / "bench.json").read_text())
    assert set(data["extras"]) >= {"cel", "outlines", "lights"}
    assert (tmp_path / "merged" / "bench.png").stat().st_size > 0
    from lighthouse.benchmark.parts import merge_bench
    from lighthouse.errors import SceneError

    with pytest.raises(SceneError, match="missing 1"):
        merge_bench([tmp_path / "parts" / "bench.part-0-of-2.json"])
    capsys.readouterr()


def main_ok(argv: list[str]) -> None:
    try:
        main(argv)
    except SystemExit as exc:
        assert not exc.code, exc.code
