"""The command line is a thin user of the Python API (issue #24): cli/ imports at most six internal
modules outside itself (the public package, its errors and the tables its options are made of),
each module stays small, and every API function the commands call works when called directly
(a real call each, on the real headless context)."""

from __future__ import annotations

import ast
import json
import os
from pathlib import Path

import numpy as np
import pytest

import lighthouse
from lighthouse.errors import ArgumentError, SceneError

ROOT = Path(__file__).parents[2]
CLI = ROOT / "lighthouse" / "cli"
SPHERE = ROOT / "scenes" / "reference_sphere.yaml"
SMALL = ["render.size=[32, 24]", "objects[0].detail=8"]
MOST_MODULES = 6
MOST_LINES = 110


def internal_imports(path: Path) -> set[str]:
    """The lighthouse modules outside lighthouse.cli that ``path`` imports, anywhere in it (inside
    functions too); ``from lighthouse import x`` counts lighthouse.x where x is a module."""
    found: set[str] = set()
    for node in ast.walk(ast.parse(path.read_text(), str(path))):
        if isinstance(node, ast.Import):
            names = [a.name for a in node.names]
        elif isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
            names = [node.module]
            if node.module == "lighthouse":
                root = ROOT / "lighthouse"
                names += [
                    f"lighthouse.{a.name}"
                    for a in node.names
                    if (root / f"{a.name}.py").is_file() or (root / a.name).is_dir()
                ]
        else:
            continue
        found |= {n for n in names if n.split(".")[0] == "lighthouse" and not n.startswith("lighthouse.cli")}
    return found


def test_the_cli_imports_at_most_six_internal_modules():
    modules = set().union(*(internal_imports(p) for p in CLI.glob("*.py")))
    assert len(modules) <= MOST_MODULES, sorted(modules)
    assert {"lighthouse", "lighthouse.errors"} <= modules
    assert not any(m.startswith(("lighthouse.api", "lighthouse.jobs", "lighthouse.frame")) for m in modules)


def test_no_cli_module_is_long():
    lines = {p.name: len(p.read_text().splitlines()) for p in CLI.glob("*.py")}
    assert max(lines.values()) <= MOST_LINES, {n: k for n, k in lines.items() if k > MOST_LINES}


def test_the_counter_sees_imports_inside_functions(tmp_path):
    module = tmp_path / "m.py"
    module.write_text(
        "import lighthouse\ndef f():\n    from lighthouse import errors, __version__\n    import lighthouse.cli.app\n"
    )
    assert internal_imports(module) == {"lighthouse", "lighthouse.errors"}


def test_render_sequence_writes_a_turntable_and_one_time(tmp_path):
    written, explained = [], []
    lighthouse.render_sequence(
        SPHERE,
        f"{tmp_path}/turn/",
        turntable=3,
        set=SMALL,
        on_written=written.append,
        on_explain=explained.append,
    )
    assert [Path(p).name for p in written] == [f"reference_sphere.000{k}.png" for k in range(3)]
    assert all(Path(p).is_file() for p in written) and explained == []
    timed = [*SMALL, "time={fps: 4, duration: 1}"]
    lighthouse.render_sequence(SPHERE, tmp_path / "still.exr", time=0.5, set=timed, on_written=written.append)
    assert Path(written[-1]) == tmp_path / "still.exr" and written[-1].is_file()
    with pytest.raises(SceneError, match="a video takes --frames or --turntable, without --format"):
        lighthouse.render_sequence(SPHERE, tmp_path / "v.mp4", turntable=2, format="png")


def test_compare_files_and_the_sheet_paths(tmp_path):
    for model in ("lambert", "phong"):
        lighthouse.render(SPHERE, set=[*SMALL, f"shading.model={model}"]).save(tmp_path / f"{model}.png")
    sheet = lighthouse.compare_files([tmp_path / "lambert.png", tmp_path / "phong.png"], diff=True)
    assert len(sheet.table["cells"]) == 2 and sheet.image.dtype == np.uint8
    path, fmt, table = lighthouse.sheet_paths(None, default=tmp_path / "sheet", table=True)
    assert (path, fmt, table) == (tmp_path / "sheet.png", "png", tmp_path / "sheet.json")
    assert sheet.save(path, fmt) == path and path.is_file()
    assert json.loads(sheet.save_table(table).read_text()) == sheet.table
    with pytest.raises(SceneError, match="contradicts --format exr"):
        lighthouse.sheet_paths(tmp_path / "s.png", "exr")


def test_compare_parts_merge_into_comparess_sheet(tmp_path):
    vary = {"shading.model": ["lambert", "phong", "blinn-phong"]}
    whole = lighthouse.compare(SPHERE, vary, set=SMALL)
    warnings: list[str] = []
    parts = [
        lighthouse.compare_part(
            SPHERE, vary, (k, 2), tmp_path / "s.png", set=SMALL, on_warning=warnings.append
        )
        for k in range(2)
    ]
    assert [p.name for p in parts] == ["s.part-0-of-2.npz", "s.part-1-of-2.npz"]
    assert lighthouse.part_kind(parts) == "compare"
    merged = lighthouse.merge_sheet(parts, keep_floats=False)
    strip = lambda t: [{k: v for k, v in c.items() if k != "render_s"} for c in t["cells"]]  # noqa: E731
    assert strip(merged.table) == strip(whole.table)
    with pytest.raises(ArgumentError):
        lighthouse.compare_part(SPHERE, vary, (2, 2), tmp_path / "s.png")
    with pytest.raises(SceneError, match="not both"):
        lighthouse.part_kind([parts[0], tmp_path / "bench.part-0-of-2.json"])


def test_bench_measures_a_part_of_the_suite(tmp_path):
    """A part other than 0 of the quick suite: its configurations measured, no extras (part 0's)."""
    run = lighthouse.bench(quick=True, frames=1, shard=(1, 9))
    assert len(run.rows) == 2 and run.extras is None and run.shard == (1, 9)
    assert all(r["draw_ms"] > 0 and r["rank"] % 9 == 1 for r in run.rows)
    path = run.write_part(tmp_path)
    assert path.name == "bench.part-1-of-9.json" and json.loads(path.read_text())["rows"] == run.rows


def test_merge_bench_joins_parts_and_writes_one_runs_tables(tmp_path):
    from lighthouse.benchmark.measure import Measurement
    from lighthouse.benchmark.report import machine as described
    from lighthouse.benchmark.suite import builtin_suite

    extras = {
        "cel": {"size": 256, "draw_ms": {"ramp, 4 steps": 7.5}},
        "outlines": {"size": 256, "draw_ms": {"none": 4.5}},
        "lights": {"size": 256, "draw_ms": {"1": 15.6}, "screen_draw_ms": {"1": 11.3}},
    }
    machine = described({"backend": "egl", "GL_RENDERER": "llvmpipe", "GL_VERSION": "4.5"})
    for k in range(2):
        rows = [
            {
                **c.as_dict(),
                **vars(Measurement(80, 1.0, 0.5, 0.4, 0.6, 1.0, 0.1, 0.7, 4.1, 0.3, 0.0)),
                "rank": r,
            }
            for r, c in enumerate(builtin_suite(quick=True))
            if r % 2 == k
        ]
        lighthouse.Bench(rows, extras if k == 0 else None, machine, True, (k, 2)).write_part(
            tmp_path / "parts"
        )
    parts = sorted((tmp_path / "parts").glob("*.json"))
    assert lighthouse.part_kind(parts) == "bench"
    run = lighthouse.merge_bench(parts, tmp_path / "out")
    assert len(run.rows) == len(builtin_suite(quick=True)) and "rank" not in run.rows[0]
    assert [p.name for p in run.write(tmp_path / "out")] == ["bench.csv", "bench.json", "bench.png"]
    assert run.summary()[0] == "cel: ramp, 4 steps 7.50 ms"
    with pytest.raises(SceneError, match="merge into a folder"):
        lighthouse.merge_bench(parts, parts[0])


def test_watch_renders_then_stops_on_an_interrupt(tmp_path):
    outcomes = []

    def stop(outcome) -> None:
        outcomes.append(outcome)
        raise KeyboardInterrupt  # what Ctrl-C raises: the watch ends, its renderer closed

    lighthouse.watch(SPHERE, tmp_path / "live.png", set=SMALL, on_result=stop)
    assert len(outcomes) == 1 and outcomes[0].ok and (tmp_path / "live.png").is_file()


def test_the_inspecting_functions(tmp_path):
    assert lighthouse.key_table("shading.").startswith("|") and "shading.model" in lighthouse.key_table()
    with pytest.raises(SceneError, match="no scene key starts with 'nope'"):
        lighthouse.key_table("nope")
    schema = json.loads(lighthouse.scene_schema())
    assert "properties" in schema
    assert json.loads(lighthouse.write_schema(tmp_path / "s.json").read_text()) == schema
    lines = list(lighthouse.shader_sources(SPHERE, set=SMALL, sources=False))
    assert lines[0].startswith("// program 1 (") and lines[1].startswith("// defines: ")
    assert any(line.startswith("#version") for line in lighthouse.shader_sources(SPHERE, set=SMALL))
    info = lighthouse.gpu_info()
    assert {"backend", "GL_RENDERER", "GL_VERSION"} <= set(info)
    check = lighthouse.check_spaces(SPHERE, set=SMALL)
    assert check.failure is None and check.lines[-1].endswith(
        "lighting spaces agree within 8-bit quantisation"
    )


def test_allow_reading_adds_to_the_process_policy(tmp_path, monkeypatch):
    from lighthouse.scene.access import ENV

    monkeypatch.setenv(ENV, "")
    lighthouse.allow_reading(tmp_path)
    assert str(tmp_path.resolve()) in os.environ[ENV]
    with pytest.raises(ArgumentError, match="is not an existing folder"):
        lighthouse.allow_reading(tmp_path / "absent")


def test_output_paths_refuses_two_scenes_writing_one_file(tmp_path):
    with pytest.raises(SceneError, match="would both write"):
        lighthouse.output_paths([SPHERE, SPHERE], str(tmp_path), None)
