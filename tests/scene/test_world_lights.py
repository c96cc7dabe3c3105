"""The typed world lights (lighthouse/scene/world_lights.py): each type has only its own fields, its
texel count is the GLSL's, and pack_lights lays them out as glsl/lib/lights_pars.glsl reads them."""

from __future__ import annotations

import re
from dataclasses import fields
from pathlib import Path

import numpy as np

from lighthouse.gpu.lights import WIDTH, pack_lights, texels_needed
from lighthouse.scene import model, resolve, scene_from_text
from lighthouse.scene.world_lights import (
    WORLD_LIGHTS,
    DirectionalWorldLight,
    PointWorldLight,
    SpotWorldLight,
)

LIGHTS_PARS = Path(__file__).parents[2] / "glsl" / "lib" / "lights_pars.glsl"
GLSL_NAMES = {"point": "POINT", "directional": "DIR", "spot": "SPOT"}


def test_the_table_is_the_scenes_light_types_in_the_textures_order():
    assert list(WORLD_LIGHTS) == list(model.LIGHT_TYPES) == ["point", "directional", "spot"]
    assert all(cls.type == t for t, cls in WORLD_LIGHTS.items())


def test_each_type_has_exactly_its_own_fields():
    names = {t: {f.name for f in fields(cls)} for t, cls in WORLD_LIGHTS.items()}
    assert names == {
        "point": {"radiance", "position", "attenuation", "range"},
        "directional": {"radiance", "direction"},
        "spot": {"radiance", "position", "direction", "attenuation", "inner", "outer", "range"},
    }
    # The scene's keys of the type, colour and intensity made one radiance, the parent applied; the
    # shadow settings stay the scene light's (render/shadow_fit.py reads them there).
    for t, cls in model.LIGHT_TYPES.items():
        keys = set(cls.__struct_fields__) - {"color", "intensity", "parent", "shadow"}
        assert names[t] == keys | {"radiance"}, t


def test_resolved_lights_are_typed_and_lack_the_other_types_fields():
    text = """
lights:
  - {type: point, position: [1, 2, 3]}
  - {type: directional, direction: [0, -2, 0]}
  - {type: spot, inner: 10, outer: 20}
objects: [{mesh: sphere}]
"""
    point, directional, spot = resolve(scene_from_text(text)).lights
    assert (type(point), type(directional), type(spot)) == (
        PointWorldLight,
        DirectionalWorldLight,
        SpotWorldLight,
    )
    assert not any(hasattr(directional, k) for k in ("position", "attenuation", "range"))
    assert not any(hasattr(point, k) for k in ("inner", "outer", "direction"))
    np.testing.assert_array_equal(directional.direction, [0, -1, 0])  # unit
    assert (spot.inner, spot.outer, point.range) == (10, 20, None)


def test_texel_counts_are_the_glsls():
    text = LIGHTS_PARS.read_text()
    glsl = {m[1]: int(m[2]) for m in re.finditer(r"const int (\w+)_TEXELS = (\d+);", text)}
    assert glsl == {GLSL_NAMES[t]: cls.TEXELS for t, cls in WORLD_LIGHTS.items()}
    assert texels_needed({"point": 2, "directional": 3, "spot": 1}) == 2 * 3 + 3 * 2 + 4


def test_pack_lights_of_one_light_of_each_type_by_hand():
    """lights_pars.glsl's layout, into a space that moves by (1, 2, 3) and scales by 2:
    point (position, 1/range), (radiance, 0), (attenuation, 0); directional (direction, 0),
    (radiance, 0); spot (position, 1/range), (radiance, cos inner), (attenuation, cos outer), (axis, 0).
    The types in that order whatever the list's order; directions unit again after the scale."""
    to_space = np.array([[2.0, 0, 0, 1], [0, 2, 0, 2], [0, 0, 2, 3], [0, 0, 0, 1]])
    spot = SpotWorldLight(
        np.array([2.0, 2, 2]), np.array([0.0, 1, 0]), np.array([0.0, 0, -1]), (1.0, 0.0, 0.0), 0.0, 60.0
    )
    point = PointWorldLight(np.array([0.5, 0.25, 1]), np.array([1.0, 0, 0]), (1.0, 0.5, 0.25), 4.0)
    directional = DirectionalWorldLight(np.array([1.0, 1, 1]), np.array([0.0, -1, 0]))
    expected = np.array(
        [
            [3, 2, 3, 0.25],  # point: 2 (1, 0, 0) + (1, 2, 3); 1/4
            [0.5, 0.25, 1, 0],
            [1, 0.5, 0.25, 0],
            [0, -1, 0, 0],  # directional
            [1, 1, 1, 0],
            [1, 4, 3, 0],  # spot: 2 (0, 1, 0) + (1, 2, 3); unbounded
            [2, 2, 2, 1],  # cos 0
            [1, 0, 0, 0.5],  # cos 60
            [0, 0, -1, 0],
        ]
    )
    texels = pack_lights([spot, point, directional], to_space)
    assert texels.shape == (WIDTH, 4) and texels.dtype == np.float32
    np.testing.assert_allclose(texels[:9], expected, atol=1e-7)
    assert not texels[9:].any()


def test_a_types_fields_are_runs_of_one_texel_a_light():
    """Field f of light i at f * n + i: the positions of every point light first, together."""
    a = PointWorldLight(np.array([1.0, 0, 0]), np.array([1.0, 2, 3]), (1.0, 0.0, 0.0))
    b = PointWorldLight(np.array([0.0, 1, 0]), np.array([4.0, 5, 6]), (0.0, 0.0, 1.0), 2.0)
    texels = pack_lights([a, b], np.eye(4))
    expected = [[1, 2, 3, 0], [4, 5, 6, 0.5], [1, 0, 0, 0], [0, 1, 0, 0], [1, 0, 0, 0], [0, 0, 1, 0]]
    np.testing.assert_allclose(texels[:6], expected)
