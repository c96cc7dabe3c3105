"""What watch watches is what the caches read while resolving (Resources.read), not a hand-kept
list of the scene's file-valued keys: a ramp image and an albedo map are watched, and a mesh
file the scene names before it exists renders when it appears, with no save of the scene."""

from __future__ import annotations

import pytest

from lighthouse.errors import SceneError
from lighthouse.scene import resolve, scene_from_text
from lighthouse.scene.resolve import Resources
from tests.live.watcher import Watcher


def test_every_file_a_resolve_reads_is_recorded_missing_ones_too(tmp_path):
    from PIL import Image

    Image.new("RGB", (4, 1), (200, 100, 50)).save(tmp_path / "ramp.png")
    res = Resources()
    text = (
        f"objects: [{{mesh: sphere, shading: {{model: cel, ramp: {{image: '{tmp_path / 'ramp.png'}'}}}}}},\n"
        f"          {{mesh: '{tmp_path / 'missing.obj'}'}}]"
    )
    with pytest.raises(SceneError, match=r"missing\.obj"):  # what the failed resolve tried is recorded
        resolve(scene_from_text(text, str(tmp_path / "s.yaml")), res)
    assert {p.name for p in res.read} >= {"ramp.png", "missing.obj"}


def test_a_mesh_named_before_it_exists_renders_when_it_appears(tmp_path):
    with Watcher(tmp_path) as w:
        w.rendered()
        w.watching()
        text = w.scene.read_text().replace("mesh: sphere, detail: 64", "mesh: later.obj")
        w.write(w.scene, text)
        error = w.wait_line(lambda s: s.startswith("error: "))
        assert "later.obj" in error
        w.write(tmp_path / "later.obj", "v -1 -1 0\nv 1 -1 0\nv 0 1 0\nf 1 2 3\n")
        w.rendered("later.obj")
        assert w.stop() == 0
