"""A mesh file's other maps on the GPU across frames (watch keeps a scene's plans and releases the
rest with Frame.retain): a kept scene's map textures stay, a dropped scene's go.

Before, retain knew the albedo maps alone: it released a kept scene's emissive map (its texture
was keyed as an albedo map's, by an image retain did not list) under the plan still drawing with
it, and never released an occlusion, metallic-roughness or normal map (a watch run grew by each)."""

from __future__ import annotations

import numpy as np

from lighthouse.scene import resolve, scene_from_text
from tests.render import test_material_maps, test_normal_maps


def scene(tmp_path, name: str):
    text = test_material_maps.SCENE.format(
        lights="[{type: point, position: [0.3, 0.2, 1]}]", model="phong", space="world", precision="fragment",
        size=16,
    )  # fmt: skip
    return resolve(scene_from_text(text, str(tmp_path / name)))


def test_retain_keeps_a_drawn_scenes_maps_and_releases_the_others(session, tmp_path):
    maps, normal = tmp_path / "maps", tmp_path / "normal"
    maps.mkdir(), normal.mkdir()
    test_material_maps.write(maps)  # occlusion and emissive
    test_normal_maps.write(normal)
    a, b = scene(maps, "s.yaml"), scene(normal, "s.yaml")
    frame = session.frame
    first = session.render(a)
    frame.retain(a)  # as watch does after a frame: a's plans kept, and what they draw with
    np.testing.assert_array_equal(session.render(a), first)
    session.render(b)
    frame.retain(b)
    assert frame.textures.bytes > 0  # b's normal map
    plain = resolve(scene_from_text("objects: [{mesh: sphere}]\n", str(tmp_path / "plain.yaml")))
    frame.retain(plain)
    assert frame.textures.bytes == 0  # nothing of a's or b's left
