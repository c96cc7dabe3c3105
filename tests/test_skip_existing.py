"""render --skip-existing (lighthouse/output/fingerprint.py, issue #13): a batch resumed renders only
what is missing or changed; every image holds the hash of what made it."""

from __future__ import annotations

import os

from PIL import Image

from lighthouse.output.fingerprint import KEY, written_hash
from tests.helpers import run_cli


def stamp(path) -> tuple:
    st = os.stat(path)
    return st.st_ino, st.st_mtime_ns  # a written image is a new file renamed over the old one


def test_a_resumed_batch_renders_only_what_is_missing_or_changed(tmp_path, capsys):
    scenes = []
    for i in range(4):
        p = tmp_path / f"s{i}.yaml"
        p.write_text(
            f"objects: [{{mesh: cube, material: {{color: [0.{i + 1}, 0.5, 0.5]}}}}]\nrender: {{size: [16, 16]}}\n"
        )
        scenes.append(str(p))
    out = tmp_path / "out"
    args = ["render", *scenes, "-o", f"{out}/", "--skip-existing", "--jobs", "1"]
    assert run_cli(*args) == 0
    first = {p.name: stamp(p) for p in out.iterdir()}
    assert len(first) == 4 and all(len(written_hash(out / n) or "") == 64 for n in first)
    capsys.readouterr()

    assert run_cli(*args) == 0  # nothing changed: nothing rendered, every path still printed
    assert {p.name: stamp(p) for p in out.iterdir()} == first
    assert len(capsys.readouterr().out.split()) == 4

    (tmp_path / "s1.yaml").write_text("objects: [{mesh: sphere}]\nrender: {size: [16, 16]}\n")  # changed
    (out / "s2.png").unlink()  # lost
    (out / "s3.png").write_bytes((out / "s3.png").read_bytes()[:100])  # a partial file (a foreign one)
    assert run_cli(*args) == 0
    now = {p.name: stamp(p) for p in out.iterdir()}
    assert now["s0.png"] == first["s0.png"]
    assert all(now[n] != first.get(n) for n in ("s1.png", "s2.png", "s3.png"))
    with Image.open(out / "s3.png") as im:
        im.load()  # whole again

    assert run_cli(*args, "--set", "render.size=[8, 8]") == 0  # an override changes every hash
    assert all(stamp(p) != now[p.name] for p in out.iterdir())


def test_the_hash_follows_the_glsl_and_is_in_exr_too(tmp_path):
    scene = tmp_path / "s.yaml"
    scene.write_text("objects: [{mesh: cube}]\nrender: {size: [16, 16]}\n")
    glsl = tmp_path / "glsl" / "lib"
    glsl.mkdir(parents=True)
    exr = tmp_path / "o.exr"
    assert run_cli("render", str(scene), "-o", str(exr), "--skip-existing") == 0
    plain = written_hash(exr)
    assert plain is not None and len(plain) == 64
    before = stamp(exr)
    assert run_cli("render", str(scene), "-o", str(exr), "--skip-existing") == 0
    assert stamp(exr) == before
    from lighthouse.shaders import builtin_glsl_dir

    source = (builtin_glsl_dir() / "lib" / "blinn_phong.glsl").read_text()
    (glsl / "blinn_phong.glsl").write_text(source + "\n// an edit\n")
    assert (
        run_cli(
            "--traceback",
            "render",
            str(scene),
            "-o",
            str(exr),
            "--skip-existing",
            "--glsl",
            str(tmp_path / "glsl"),
        )
        == 0
    )
    assert stamp(exr) != before and written_hash(exr) not in (None, plain)
    png = tmp_path / "o.png"
    assert run_cli("render", str(scene), "-o", str(png)) == 0
    with Image.open(png) as im:
        assert im.info[KEY] == plain  # written without the flag too, so a later run can resume
