"""A light type added as the table says one is (docs/contributing.md): a table entry (its scene
struct, world light and record) and a GLSL chunk, nothing else. It validates, resolves, packs,
compiles, draws forward and in screen space beside the built-in types, and renders its own
formula, worked here in NumPy: Lambert under a point light whose radiance falls off as 1 / (1 + d).

The scene model's union of light structs is built from the table when lighthouse.scene.model is
first imported, which the session has done, so this test builds its scene light directly rather
than from YAML; a type added to the table's list gets its YAML key there."""

from __future__ import annotations

import dataclasses
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import msgspec
import numpy as np
import pytest

from lighthouse.scene import load_scene, resolve
from lighthouse.scene.fields import Vec3, doc
from lighthouse.scene.lights import TABLE, world
from lighthouse.scene.lights.entry import LightType
from lighthouse.scene.lights.keys import SceneLight
from lighthouse.scene.validate import check_scene
from lighthouse.shaders import scene_programs
from tests.handderived.floor import SIZE, unit, world_points

GLSL = Path(__file__).parent / "data" / "added_light" / "glsl"


class SoftLight(SceneLight, tag="soft"):
    position: doc(Vec3, "light position") = (0.0, 2.0, 0.0)


@dataclass(frozen=True, eq=False)
class SoftWorldLight(world.WorldLight, kind="soft", texels=2):
    position: np.ndarray

    @classmethod
    def from_scene(cls, light, parent):
        return cls(world.radiance(light), world.point(light, parent))

    @classmethod
    def texels(cls, group: Sequence[SoftWorldLight], world_to_space: np.ndarray) -> np.ndarray:
        rec = np.zeros((len(group), cls.TEXELS, 4))
        rec[:, 0, :3] = world.rows(world_to_space, np.array([li.position for li in group]), 1.0)
        rec[:, 1, :3] = [li.radiance for li in group]
        return rec


SOFT = LightType("soft", SoftLight, SoftWorldLight, macro="SOFT", chunk="lights/soft.glsl")

SCENE = """
camera: {position: [0, 4, 0], target: [0, 0, 0], up: [0, 0, -1], projection: orthographic, height: 4}
objects: [{mesh: plane, detail: 1, scale: 4, material: {color: [0.8, 0.6, 0.4]}}]
shading: {model: lambert, space: SPACE}
render: {size: [64, 48], samples: 1, background: [0, 0, 0, 0]}
shaders: glsl
lights: []
"""
SOFTS = [SoftLight(position=(0.7, 1.5, -0.4), color=(1.0, 0.9, 0.8), intensity=2.0)]
DIRECTIONAL = msgspec.convert(
    {"type": "directional", "direction": [0.3, -1, 0.2], "intensity": 0.1}, TABLE["directional"].struct
)


@pytest.fixture
def added(monkeypatch):
    monkeypatch.setitem(TABLE, "soft", SOFT)  # after the built-in types: the texture's last block


def scene_with(tmp_path: Path, space: str, lights: list):
    (tmp_path / "glsl").symlink_to(GLSL, target_is_directory=True)
    path = tmp_path / "scene.yaml"
    path.write_text(SCENE.replace("SPACE", space))
    file = load_scene(path)
    typed = msgspec.structs.replace(file.scene, lights=lights)
    check_scene(typed, file.source)
    return resolve(dataclasses.replace(file, scene=typed))


def expected(lights: list) -> np.ndarray:
    """Lambert by hand: albedo times the sum of max(0, N.L) times each light's radiance, the soft
    light's over 1 + d; the floor's normal is +Y."""
    P = world_points()
    out = np.zeros(P.shape)
    albedo = np.array([0.8, 0.6, 0.4])
    for li in lights:
        radiance = np.array(li.color) * li.intensity
        if li.type == "soft":
            to = np.array(li.position) - P
            d = np.linalg.norm(to, axis=-1, keepdims=True)
            L, radiance = to / d, radiance / (1 + d)
        else:
            L = np.broadcast_to(-unit(li.direction), P.shape)
        out += albedo * np.maximum(L[..., 1:2], 0) * radiance
    return out


@pytest.mark.parametrize("space", ["eye", "world", "screen"])
def test_an_added_light_type_renders_its_own_formula(session, tmp_path, added, space):
    lights = [DIRECTIONAL, *SOFTS]
    scene = scene_with(tmp_path, space, lights)
    assert scene.light_counts["soft"] == 1 and type(scene.lights[1]) is SoftWorldLight
    img = session.render(scene)
    assert img.shape == (SIZE[1], SIZE[0], 4) and np.all(img[..., 3] == 1.0)
    want = expected(lights)
    # Measured: 2.3e-7 of a linear value at most forward (float32 against float64), 4.3e-4 in
    # screen space (the geometry buffer's stored normal and depth).
    assert np.abs(img[..., :3] - want).max() < (1e-3 if space == "screen" else 1e-6)
    # The soft light is what lights most of it: the image is not the directional light's alone.
    assert expected(SOFTS).mean() > expected([DIRECTIONAL]).mean()


def test_its_defines_and_chunk_come_from_the_table(tmp_path, added):
    scene = scene_with(tmp_path, "eye", [DIRECTIONAL, *SOFTS])
    (_, _, defines, _, _), *_ = [p for p in scene_programs(scene) if p[0] == "forward"]
    # The directional light's block (2 texels) first, then the soft one's, 2 texels a light.
    assert (defines["NUM_SOFT_LIGHTS"], defines["SOFT_TEXELS"], defines["SOFT_BASE"]) == ("1", "2", "2")
    assert defines["SOFT_LIGHT(i, s)"] == "soft_light(i, s.position)"
    assert "RE_Direct(SOFT_LIGHT(i, s), s, r)" in defines["ADD_OTHER_LIGHTS(s, r)"]


def test_its_problems_are_located_at_its_key(tmp_path, monkeypatch):
    """An entry's check is the scene's validation of that type: its error names the key."""
    from lighthouse.errors import SceneError

    far = dataclasses.replace(SOFT, check=lambda li: ("position", "too far") if li.position[1] > 10 else None)
    monkeypatch.setitem(TABLE, "soft", far)
    with pytest.raises(SceneError, match=r"lights\[0\]\.position: too far"):
        scene_with(tmp_path, "eye", [SoftLight(position=(0, 11, 0))])
