"""The gallery's build hook (docs/hooks/gallery.py): a scene that fails to render fails the build,
naming every scene that failed; the page shows each scene's command, image, YAML and own GLSL."""

from __future__ import annotations

import importlib.util
from pathlib import Path

import pytest
from mkdocs.exceptions import PluginError

ROOT = Path(__file__).parents[2]


@pytest.fixture(scope="module")
def hook():
    spec = importlib.util.spec_from_file_location("gallery_hook", ROOT / "docs" / "hooks" / "gallery.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_a_scene_that_fails_to_render_fails_the_build_naming_each(hook, tmp_path):
    good = tmp_path / "good.yaml"
    good.write_text("objects: [{mesh: sphere}]\nrender: {size: [32, 24]}\n")
    laser = tmp_path / "laser.yaml"
    laser.write_text("lights: [{type: laser}]\nobjects: [{mesh: sphere}]\n")
    gone = tmp_path / "gone.yaml"
    with pytest.raises(PluginError) as caught:
        hook.render_all([good, laser, gone])
    message = str(caught.value)
    assert message.startswith("gallery: example scenes failed to render:")
    assert "laser.yaml: SceneError:" in message and "'laser'" in message
    assert "gone.yaml:" in message
    assert "good.yaml" not in message


def test_the_page_lists_every_example_with_its_command_yaml_and_glsl(hook):
    scenes = hook.example_scenes()
    assert {s.name for s in scenes} >= {"minimal.yaml", "custom_rim.yaml", "world.yaml"}
    page = hook.gallery_page(scenes)
    for scene in scenes:
        assert f"lighthouse render {scene.name} -o {scene.stem}.png" in page
        assert f"](gallery/{scene.stem}.png)" in page
        assert f'yaml title="{scene.name}"' in page
    assert 'glsl title="custom_rim.glsl"' in page


def test_a_code_fence_outlasts_the_backticks_inside_it(hook):
    assert hook.fence("a ```` b", "yaml").startswith("````` yaml\n")
    assert hook.fence("plain", "shell") == "``` shell\nplain\n```"
