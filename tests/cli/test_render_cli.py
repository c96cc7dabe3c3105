"""The render command as a user runs it: batches in one process, failures reported, exit statuses."""

from __future__ import annotations

import shutil
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).parents[2]
SCENES = sorted((ROOT / "scenes").glob("*.yaml"))


def run(*args: str, cwd: Path | None = None) -> subprocess.CompletedProcess:
    return subprocess.run(
        [sys.executable, "-m", "lighthouse", *args],
        capture_output=True,
        text=True,
        cwd=cwd or ROOT,
        timeout=300,
    )


def test_many_scenes_render_in_one_process_with_one_context(tmp_path):
    r = run("render", *map(str, SCENES), "-o", str(tmp_path), "--size", "64x48", "-v", "--jobs", "1")
    assert r.returncode == 0, r.stderr
    written = r.stdout.split()
    assert sorted(Path(p).name for p in written) == sorted(f"{s.stem}.png" for s in SCENES)
    assert all(Path(p).stat().st_size > 0 for p in written)
    summary = r.stderr.strip().splitlines()[-1]
    assert "1 context" in summary
    compiled = int(summary.split("program(s) compiled")[0].split(";")[-1])
    reused = int(summary.split("compiled, ")[1].split()[0])
    assert reused > 0 and compiled < sum(1 for _ in SCENES) * 3  # programs shared across scenes


def test_a_failing_scene_is_reported_and_the_others_still_render(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text("objects: [{mesh: sphere}]\nshading: {model: phongg}\n")
    broken = tmp_path / "broken.yaml"
    broken.write_text("objects: [{mesh: missing.obj}]\n")
    good = tmp_path / "good.yaml"
    shutil.copy(ROOT / "scenes" / "minimal.yaml", good)
    out = tmp_path / "out"
    r = run("render", str(bad), str(good), str(broken), "-o", str(out), "--size", "32x32")
    assert r.returncode == 2  # bad input among the failures
    assert [Path(p).name for p in r.stdout.split()] == ["good.png"]
    errors = [line for line in r.stderr.splitlines() if line.startswith("error: ")]
    assert len(errors) == 2 and "bad.yaml:2:18: shading.model" in errors[0] and "missing.obj" in errors[1]
    assert sorted(p.name for p in out.iterdir()) == ["good.png"]


def test_exit_status_one_for_a_failed_render(tmp_path):
    glsl = tmp_path / "glsl" / "lib"
    glsl.mkdir(parents=True)
    (glsl / "phong.glsl").write_text("#ifdef MODEL_PHONG\nthis does not compile\n#endif\n")
    out = tmp_path / "x.png"
    r = run(
        "render", str(ROOT / "scenes" / "phong_sphere.yaml"), "--glsl", str(tmp_path / "glsl"), "-o", str(out)
    )
    assert r.returncode == 1 and not out.exists()
    # Your --glsl file, as a path from the working folder (here outside it: absolute), never the
    # built-in glsl/ name it overrides.
    assert r.stderr.startswith(f"error: {tmp_path.resolve()}/glsl/lib/phong.glsl:2: "), r.stderr
    assert "fragment shader" in r.stderr.splitlines()[0]


def test_info_names_the_backend_and_renderer():
    r = run("info")
    assert r.returncode == 0
    keys = dict(line.split(": ", 1) for line in r.stdout.splitlines())
    assert (
        keys["backend"] in ("egl", "osmesa") and keys["GL_VERSION"] and int(keys["max_texture_size"]) >= 4096
    )


def test_both_backends_render_the_same_image(tmp_path):
    outs = []
    for backend in ("egl", "osmesa"):
        out = tmp_path / f"{backend}.exr"
        r = run(
            "--backend",
            backend,
            "render",
            str(ROOT / "scenes" / "phong_sphere.yaml"),
            "-o",
            str(out),
            "--size",
            "64x64",
        )
        assert r.returncode == 0, r.stderr
        outs.append(out.read_bytes())
    assert outs[0] == outs[1]  # the same llvmpipe behind both: the same floats


def test_shaders_prints_the_assembled_programs():
    r = run("shaders", str(ROOT / "scenes" / "precision.yaml"))
    assert r.returncode == 0
    assert r.stdout.count("// program ") == 3  # face, vertex, fragment
    assert r.stdout.count("#version 330 core") == 6 and "#define PRECISION_VERTEX" in r.stdout


def test_usage_errors_exit_two():
    assert run("render").returncode == 2
    assert run("render", "x.yaml", "--format", "jpg").returncode == 2


def test_several_scenes_with_an_image_file_name_for_output_are_an_error(tmp_path):
    two = [str(ROOT / "scenes" / "minimal.yaml"), str(ROOT / "scenes" / "phong_sphere.yaml")]
    for name in ("renders.png", "renders.EXR"):
        r = run("render", *two, "-o", str(tmp_path / name), "--size", "16x16")
        assert r.returncode == 2, r.stderr
        assert r.stderr.count("\n") == 1 and r.stderr.startswith(f"error: -o {tmp_path / name}: 2 scenes need a folder")
        assert f"-o {tmp_path / 'renders'}/" in r.stderr and not r.stdout
    assert not list(tmp_path.iterdir())  # no folder named like an image


def test_several_scenes_go_into_an_existing_folder_even_one_named_like_an_image(tmp_path):
    folder = tmp_path / "renders.png"
    folder.mkdir()
    two = [str(ROOT / "scenes" / "minimal.yaml"), str(ROOT / "scenes" / "phong_sphere.yaml")]
    r = run("render", *two, "-o", str(folder), "--size", "16x16")
    assert r.returncode == 0, r.stderr
    assert sorted(p.name for p in folder.iterdir()) == ["minimal.png", "phong_sphere.png"]


def test_compare_applies_the_same_output_rules(tmp_path):
    """A suffix that contradicts --format is an error before anything renders, as in render; the
    default sheet name takes the format's suffix (not ``_sheet.png.exr``)."""
    scene = tmp_path / "ball.yaml"
    shutil.copy(ROOT / "scenes" / "minimal.yaml", scene)
    r = run("compare", str(scene), "--vary", "shading.model=lambert", "--format", "png", "-o", str(tmp_path / "s.exr"))
    assert r.returncode == 2 and r.stderr == f"error: -o {tmp_path / 's.exr'}: the suffix .exr contradicts --format png\n"
    r = run("compare", str(scene), "--vary", "shading.model=lambert", "--format", "exr", "--size", "16x16")
    assert r.returncode == 0, r.stderr
    assert r.stdout.split() == [str(tmp_path / "ball_sheet.exr")] and (tmp_path / "ball_sheet.exr").exists()


def test_bench_output_named_like_one_of_its_files_is_an_error(tmp_path):
    r = run("bench", "--quick", "-o", str(tmp_path / "bench.png"))
    assert r.returncode == 2 and r.stderr.count("\n") == 1, r.stderr
    assert r.stderr.startswith(f"error: -o {tmp_path / 'bench.png'}: bench writes bench.csv") and not r.stdout
    assert not list(tmp_path.iterdir())


def test_one_scene_with_o_ending_in_a_slash_is_written_into_that_new_folder(tmp_path):
    """-o newdir/ asks for a folder even when it does not exist yet (a Path would drop the slash)."""
    scene = tmp_path / "one.yaml"
    scene.write_text("objects: [{mesh: sphere}]\nrender: {size: [16, 16]}\n")
    r = run("render", str(scene), "-o", f"{tmp_path / 'newdir'}/")
    assert r.returncode == 0, r.stderr
    assert Path(r.stdout.strip()) == tmp_path / "newdir" / "one.png" and (tmp_path / "newdir" / "one.png").is_file()
