"""``lighthouse watch`` driven for real: edits to shaders, the scene and a mesh show in the image;
errors keep the last good image and print the mapped file:line; the loop survives everything."""

from __future__ import annotations

import os
import time

import numpy as np
import pytest
from PIL import Image

from tests.live.watcher import Watcher

DIFFUSE = "    r.diffuse += light.radiance * u_kd * s.albedo * NL;"
GREEN = "    r.diffuse += light.radiance * u_kd * s.albedo * NL * vec3(0.1, 1.0, 0.1);"


def pixels(path):
    return np.asarray(Image.open(path).convert("RGB")).astype(int)


@pytest.fixture
def watcher(tmp_path):
    with Watcher(tmp_path) as w:
        w.rendered()
        w.watching()
        yield w
        assert w.stop() == 0  # Ctrl-C exits cleanly


def test_a_shader_colour_change_shows_in_the_pixels(watcher):
    before = pixels(watcher.out)[48, 48]
    watcher.edit(watcher.dir / "glsl" / "lib" / "blinn_phong.glsl", DIFFUSE, GREEN)
    line = watcher.rendered("blinn_phong.glsl")
    assert "blinn_phong.glsl changed: 1 program(s) compiled" in line
    after = pixels(watcher.out)[48, 48]
    assert after[0] < before[0] - 40 and abs(after[1] - before[1]) < 40  # red gone, green kept


def test_a_syntax_error_keeps_the_last_image_and_names_the_line(watcher):
    shader = watcher.dir / "glsl" / "lib" / "blinn_phong.glsl"
    good = watcher.out.read_bytes()
    line_no = next(i for i, t in enumerate(shader.read_text().splitlines(), 1) if "vec3 H =" in t)
    # Saved in place (truncate, then write): a loaded machine can show the watcher the empty file
    # first, and each state of the file may be reported: wait for the error of the whole file.
    watcher.edit(shader, "    vec3 H = ", "    vec3 H = oops ", in_place=True)
    error = watcher.wait_line(lambda s: s.startswith(f"error: glsl/lib/blinn_phong.glsl:{line_no}: "))
    assert "fragment shader" in error
    watcher.wait_line(lambda s: "keeping the last good image" in s)
    assert watcher.out.read_bytes() == good
    watcher.edit(shader, "    vec3 H = oops ", "    vec3 H = ", in_place=True)  # fixed: it renders again
    assert "1 program(s) compiled" in watcher.rendered("blinn_phong.glsl")


def test_a_yaml_edit_re_renders_without_compiling(watcher):
    watcher.edit(watcher.scene, "color: [0.8, 0.3, 0.2]", "color: [0.2, 0.3, 0.8]")
    line = watcher.rendered("s.yaml")
    assert line.startswith("s.yaml changed: 0 program(s) compiled")
    r, _, b = pixels(watcher.out)[48, 48]
    assert b > r


def test_deleting_and_recreating_the_scene_keeps_it_alive(watcher):
    text = watcher.scene.read_text()
    watcher.scene.unlink()
    tmp = watcher.dir / ".s.yaml.tmp"
    tmp.write_text(text.replace("ka: 0.1", "ka: 0.4"))
    tmp.rename(watcher.scene)  # as editors save: delete, write elsewhere, rename into place
    watcher.rendered("s.yaml")
    assert watcher.proc.poll() is None


def test_a_yaml_error_is_reported_like_render_and_fixed_by_the_next_save(watcher):
    watcher.edit(watcher.scene, "model: blinn-phong", "model: blinn-phongg")
    error = watcher.wait_line(lambda s: s.startswith("error: "))
    assert error.startswith("error: s.yaml:") and "shading.model: 'blinn-phongg' is not one of" in error
    watcher.edit(watcher.scene, "model: blinn-phongg", "model: phong")
    watcher.rendered("s.yaml")


TRIANGLE = "v -1 -1 0\nv 1 -1 0\nv 0 1 0\nvn 0 0 1\nf 1//1 2//1 3//1\n"
SQUARE = "v -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\nvn 0 0 1\nf 1//1 2//1 3//1\nf 1//1 3//1 4//1\n"


def test_a_mesh_edit_reloads_that_mesh(tmp_path):
    (tmp_path / "tri.obj").write_text(TRIANGLE)
    with Watcher(tmp_path) as w:
        w.rendered()
        w.watching()
        w.edit(w.scene, "mesh: sphere, detail: 64", "mesh: tri.obj")
        w.rendered("s.yaml")
        covered_before = (pixels(w.out).sum(-1) > 0).sum()
        w.write(tmp_path / "tri.obj", SQUARE)
        line = w.rendered("tri.obj")
        assert line.startswith("tri.obj changed: 0 program(s) compiled")
        assert (pixels(w.out).sum(-1) > 0).sum() > 1.5 * covered_before  # a square now, not a triangle
        assert w.stop() == 0


def test_an_edit_while_the_watcher_takes_on_a_new_folder_is_seen(tmp_path):
    # A mesh outside every watched folder: the render that first uses it moves the watcher on to
    # its folder too, and the edit made right after that render must not fall between watchers.
    meshes = tmp_path.parent / f"{tmp_path.name}-meshes"
    meshes.mkdir()
    tri = meshes / "tri.obj"
    tri.write_text(TRIANGLE)
    os.utime(tri, (time.time() - 3600,) * 2)  # long saved (else re-read as written meanwhile)
    with Watcher(tmp_path, "--allow-read", str(meshes)) as w:  # outside the scene's folder
        w.rendered()
        w.watching()
        w.edit(w.scene, "mesh: sphere, detail: 64", f"mesh: ../{meshes.name}/tri.obj")
        w.rendered("s.yaml")
        w.write(tri, SQUARE)  # at once: while the watcher moves on, as likely as not
        # Only this write can make that render: the mesh was saved long before the watcher began.
        assert "tri.obj changed: 0 program(s) compiled" in w.rendered("tri.obj")
        assert w.stop() == 0


def test_a_custom_models_file_recompiles_on_each_save_and_its_errors_name_it(tmp_path):
    """shading.glsl is watched (resolve records it; the program was assembled from it): a save
    recompiles, an error names the file at its own line and keeps the last image, a fix renders."""
    from tests.live.watcher import ROOT

    model = tmp_path / "custom_wrap.glsl"
    model.write_text((ROOT / "scenes" / "custom_wrap.glsl").read_text())
    with Watcher(tmp_path, scene="custom_wrap.yaml") as w:
        w.rendered()
        w.watching()
        before = pixels(w.out)[48, 48]
        ambient = "{ return u_ka * albedo; }"
        w.edit(model, ambient, "{ return u_ka * albedo + vec3(0.0, 0.4, 0.0); }")
        assert "custom_wrap.glsl changed: 1 program(s) compiled" in w.rendered("custom_wrap.glsl")
        after = pixels(w.out)[48, 48]
        assert after[1] > before[1] + 40 and abs(after[0] - before[0]) < 20  # the ambient's green
        good = w.out.read_bytes()
        line_no = next(i for i, t in enumerate(model.read_text().splitlines(), 1) if "custom_ambient" in t)
        w.edit(model, "vec3(0.0, 0.4, 0.0); }", "vec3(0.0, 0.4, 0.0) oops; }")
        # The watcher runs in tmp_path: the file as a path from there.
        w.wait_line(lambda s: s.startswith(f"error: custom_wrap.glsl:{line_no}: "))
        w.wait_line(lambda s: "keeping the last good image" in s)
        assert w.out.read_bytes() == good
        w.edit(model, " oops; }", "; }")
        assert "1 program(s) compiled" in w.rendered("custom_wrap.glsl")
        assert w.stop() == 0
