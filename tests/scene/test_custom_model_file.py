"""A custom model's file and a scene's shaders: folder as resolving reads them (lighthouse/scene/
custom_model.py), in-process: each failure located at its key, the file recorded for watch whether
or not it exists, nothing read for a scene whose model is not custom. (Mutation runs do not see
what a subprocess does: these are the in-process half of tests/hostile/test_watch_hostile.py.)"""

from __future__ import annotations

import os

import pytest

from lighthouse import limits
from lighthouse.errors import SceneError
from lighthouse.scene import resolve, scene_from_text
from lighthouse.scene.resolve import Resources

OBJECTS = "objects: [{mesh: sphere}]\n"


def _resolve(tmp_path, shading: str, res: Resources | None = None):
    return resolve(scene_from_text(f"shading: {shading}\n{OBJECTS}", str(tmp_path / "s.yaml")), res)


def test_a_missing_file_is_located_and_watched(tmp_path):
    res = Resources()
    with pytest.raises(SceneError, match=r"s\.yaml:1:\d+: shading\.glsl: GLSL file not found: nope\.glsl$"):
        _resolve(tmp_path, "{model: custom, glsl: nope.glsl}", res)
    assert tmp_path / "nope.glsl" in res.read  # watch renders once it appears


def test_the_file_is_resolved_recorded_and_digested(tmp_path):
    # (shading.glsl on another model is validation's error: "applies to custom shading, not phong")
    (tmp_path / "m.glsl").write_text("// mine\n")
    res = Resources()
    scene = _resolve(tmp_path, "{model: custom, glsl: m.glsl}", res)
    assert scene.nodes[0].model_file.path == tmp_path / "m.glsl" and tmp_path / "m.glsl" in res.read


@pytest.mark.parametrize(
    ("make", "fragment"),
    [
        (lambda p: os.mkfifo(p), "it is a FIFO, not a regular file"),
        (lambda p: p.mkdir(), "it is a directory, not a regular file"),
        (
            lambda p: p.write_bytes(b"/" * (limits.MAX_GLSL_BYTES + 1)),
            f"over the limit of {limits.MAX_GLSL_BYTES}",
        ),
    ],
    ids=["fifo", "folder", "oversized"],
)
def test_what_is_not_a_glsl_file_is_refused_before_it_is_opened(tmp_path, make, fragment):
    make(tmp_path / "m.glsl")
    with pytest.raises(SceneError, match=r"s\.yaml:1:\d+: shading\.glsl: .*cannot read GLSL file: ") as err:
        _resolve(tmp_path, "{model: custom, glsl: m.glsl}")
    assert fragment in str(err.value)


def test_a_file_at_the_glsl_bound_is_read(tmp_path):
    (tmp_path / "m.glsl").write_bytes(b"/" * limits.MAX_GLSL_BYTES)
    assert _resolve(tmp_path, "{model: custom, glsl: m.glsl}").nodes[0].model_file is not None


def test_a_shaders_folder_that_cannot_be_looked_up_is_located(tmp_path):
    text = f"shaders: {'a' * 300}\n{OBJECTS}"  # a name past NAME_MAX: the lookup itself fails
    with pytest.raises(SceneError, match=r"s\.yaml:1:10: shaders: 'a+.*' cannot be used as a folder: "):
        resolve(scene_from_text(text, str(tmp_path / "s.yaml")))


def test_an_objects_own_file_is_located_at_its_own_key(tmp_path):
    text = "objects: [{mesh: sphere, shading: {model: custom, glsl: nope.glsl}}]\n"
    with pytest.raises(SceneError, match=r"s\.yaml:1:\d+: objects\[0\]\.shading\.glsl: GLSL file not found"):
        resolve(scene_from_text(text, str(tmp_path / "s.yaml")))


def test_a_file_in_a_glsl_root_outside_the_scenes_folders_is_read(tmp_path, monkeypatch):
    """GLSL may come from the GLSL roots (a --glsl folder): another file there may not."""
    (tmp_path / "scene").mkdir()
    (tmp_path / "glsl").mkdir()
    (tmp_path / "glsl" / "m.glsl").write_text("// mine\n")
    monkeypatch.chdir(tmp_path / "scene")
    res = Resources(glsl=(tmp_path / "glsl",))
    scene = _resolve(tmp_path / "scene", "{model: custom, glsl: ../glsl/m.glsl}", res)
    assert scene.nodes[0].model_file.path == tmp_path / "glsl" / "m.glsl"
    with pytest.raises(SceneError, match="is outside the folders this scene may read"):
        _resolve(tmp_path / "scene", "{model: custom, glsl: ../glsl/m.glsl}", Resources())


def test_two_files_of_the_same_text_are_two_programs(tmp_path):
    """The digest is of the path and the text: the cache key of each file's program differs."""
    for name in ("a.glsl", "b.glsl"):
        (tmp_path / name).write_text("// the same\n")
    a, b = (
        _resolve(tmp_path, f"{{model: custom, glsl: {n}}}").nodes[0].model_file for n in ("a.glsl", "b.glsl")
    )
    assert a.digest != b.digest and a.define != b.define


def test_a_file_that_fails_to_read_says_why_in_words(tmp_path, monkeypatch):
    """A read that fails after the checks (EACCES for another user: this suite runs as root, which
    permission bits do not stop, so the failure is the OS's own error raised in its place)."""
    from pathlib import Path

    (tmp_path / "m.glsl").write_text("// mine\n")
    real = Path.read_bytes

    def denied(self):
        if self.name == "m.glsl":
            raise PermissionError(13, "Permission denied", str(self))
        return real(self)

    monkeypatch.setattr(Path, "read_bytes", denied)
    with pytest.raises(SceneError) as err:
        _resolve(tmp_path, "{model: custom, glsl: m.glsl}")
    assert str(err.value).endswith(": shading.glsl: 'm.glsl' cannot be read: Permission denied")
