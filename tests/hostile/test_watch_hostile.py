"""Hostile saves of the scene under ``lighthouse watch``: each is one located error line, the last
good image stays, and watching goes on (the next good save renders). Event-driven: every wait is
for the watcher's own line."""

from __future__ import annotations

import os

import pytest

from tests.hostile.harness import ROOT
from tests.live.watcher import Watcher

ALIAS_BOMB = "a: &a [1,1,1,1,1,1,1,1,1]\n" + "".join(
    f"{n}: &{n} [{','.join([f'*{p}'] * 9)}]\n" for p, n in zip("abcdefgh", "bcdefghi", strict=True)
)
SHADING = "shading: {model: blinn-phong, precision: fragment, space: world}"
HOSTILE = {
    "nesting": ("x: " + "[" * 1000 + "]" * 1000 + "\n", "invalid YAML: nested deeper than 64 levels"),
    "control character": ("x: \x01\n", "control character #x0001 is not allowed"),
    "alias bomb": (ALIAS_BOMB, "once aliases are expanded"),
    "float32": (None, "objects[0].translate[0]: 1e+300 is beyond float32's finite range"),
}


@pytest.fixture
def watcher(tmp_path, monkeypatch):
    monkeypatch.setenv("PYTHONPATH", os.pathsep.join([str(ROOT), os.environ.get("PYTHONPATH", "")]))
    with Watcher(tmp_path) as w:
        w.rendered()
        w.watching()
        yield w
        assert w.stop() == 0


def test_hostile_saves_keep_the_last_image_and_the_watch(watcher):
    good_text, good_png = watcher.scene.read_text(), watcher.out.read_bytes()
    for name, (extra, fragment) in HOSTILE.items():
        hostile = good_text + extra if extra else good_text.replace("detail: 64", "translate: [1e300, 0, 0]")
        watcher.write(watcher.scene, hostile)
        error = watcher.wait_line(lambda s: s.startswith(("error: ", "internal error")))
        assert error.startswith("error: s.yaml:") and fragment in error, (name, error)
        watcher.wait_line(lambda s: "keeping the last good image" in s)
        assert watcher.out.read_bytes() == good_png, name
    watcher.write(watcher.scene, good_text.replace("ka: 0.1", "ka: 0.4"))
    watcher.rendered("s.yaml")
    assert watcher.proc.poll() is None


def test_hostile_files_a_save_names_keep_the_last_image_and_the_watch(watcher):
    """Files the scene comes to name: an image claiming 100 000 x 100 000 pixels in a few bytes, a
    mesh beyond float32, a FIFO as the mesh. Each is one located error; the next good save renders."""
    from tests.hostile.test_files import png_header

    png_header(watcher.dir / "bomb.png", 100_000, 100_000)
    (watcher.dir / "far.obj").write_text("v 0 0 0\nv 1e39 0 0\nv 0 1 0\nf 1 2 3\n")
    os.mkfifo(watcher.dir / "pipe.obj")
    good_text, good_png = watcher.scene.read_text(), watcher.out.read_bytes()
    sphere = "mesh: sphere, detail: 64, material: {"
    cases = {
        "bomb image": (sphere + "albedo_map: bomb.png, ", "objects[0].material.albedo_map"),
        "mesh beyond float32": ("mesh: far.obj, material: {", "objects[0].mesh"),
        "fifo mesh": ("mesh: pipe.obj, material: {", "objects[0].mesh"),
    }
    for name, (replacement, where) in cases.items():
        watcher.write(watcher.scene, good_text.replace(sphere, replacement))
        error = watcher.wait_line(lambda s: s.startswith(("error: ", "internal error")))
        assert error.startswith("error: s.yaml:") and f" {where}: " in error, (name, error)
        watcher.wait_line(lambda s: "keeping the last good image" in s)
        assert watcher.out.read_bytes() == good_png, name
    watcher.write(watcher.scene, good_text.replace("ka: 0.1", "ka: 0.4"))
    watcher.rendered("s.yaml")
    assert watcher.proc.poll() is None


def test_hostile_glsl_files_keep_the_last_image_and_the_watch(watcher):
    """A custom model's file that is a FIFO (it blocked the watch for good), /dev/zero (it grew
    without end), a file over the GLSL bound, or a file outside the folders the scene may read:
    each is one located error at shading.glsl, before it is opened; the next good save renders."""
    from lighthouse import limits

    os.mkfifo(watcher.dir / "pipe.glsl")
    (watcher.dir / "huge.glsl").write_bytes(b"// " + b"x" * limits.MAX_GLSL_BYTES)
    good_text, good_png = watcher.scene.read_text(), watcher.out.read_bytes()
    assert SHADING in good_text
    cases = {
        "fifo": ("pipe.glsl", "it is a FIFO, not a regular file"),
        "device": ("/dev/zero", "is outside the folders this scene may read"),
        "huge": ("huge.glsl", f"over the limit of {limits.MAX_GLSL_BYTES}"),
        "outside": ("../secret.glsl", "is outside the folders this scene may read"),
    }
    for name, (glsl, fragment) in cases.items():
        custom = f"shading: {{model: custom, glsl: '{glsl}', precision: fragment, space: world}}"
        watcher.write(watcher.scene, good_text.replace(SHADING, custom))
        error = watcher.wait_line(lambda s: s.startswith(("error: ", "internal error")))
        assert error.startswith("error: s.yaml:") and " shading.glsl: " in error, (name, error)
        assert fragment in error, (name, error)
        watcher.wait_line(lambda s: "keeping the last good image" in s)
        assert watcher.out.read_bytes() == good_png, name
    watcher.write(watcher.scene, good_text.replace("ka: 0.1", "ka: 0.4"))
    watcher.rendered("s.yaml")
    assert watcher.proc.poll() is None
