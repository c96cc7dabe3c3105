"""The typed world lights (lighthouse/scene/lights/): each type has only its own fields, the GLSL's
record sizes and bases are its table's, and pack_lights lays them out as glsl/lights/ reads them."""

from __future__ import annotations

from dataclasses import fields

import numpy as np

from lighthouse.gpu.lights import WIDTH, pack_lights, texels_needed
from lighthouse.scene import model, resolve, scene_from_text
from lighthouse.scene.lights import TABLE
from lighthouse.scene.lights.directional import DirectionalWorldLight
from lighthouse.scene.lights.disk import DiskWorldLight
from lighthouse.scene.lights.point import PointWorldLight
from lighthouse.scene.lights.rect import RectWorldLight
from lighthouse.scene.lights.spot import SpotWorldLight
from lighthouse.shaders.light_defines import light_defines

WORLD_LIGHTS = {t: entry.world for t, entry in TABLE.items()}


def test_the_table_is_the_scenes_light_types_in_the_textures_order():
    assert list(WORLD_LIGHTS) == list(model.LIGHT_TYPES) == ["point", "directional", "spot", "rect", "disk"]
    assert all(cls.type == t for t, cls in WORLD_LIGHTS.items())
    assert all(model.LIGHT_TYPES[t] is entry.struct for t, entry in TABLE.items())


def test_each_type_has_exactly_its_own_fields():
    names = {t: {f.name for f in fields(cls)} - {"shadow"} for t, cls in WORLD_LIGHTS.items()}
    assert names == {
        "point": {"radiance", "position", "attenuation", "range"},
        "directional": {"radiance", "direction"},
        "spot": {"radiance", "position", "direction", "attenuation", "inner", "outer", "range"},
        "rect": {"radiance", "position", "direction", "up", "size"},
        "disk": {"radiance", "position", "direction", "up", "radius"},
    }
    # The scene's keys of the type, colour and intensity made one radiance, the parent applied; the
    # shadow settings (every world light has ``shadow``: None where it casts none) are carried.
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


def test_the_glsls_record_sizes_and_bases_are_the_tables():
    """Two point lights (3 texels each), three directional (2), one spot (4), none of the area
    types: the bases by hand, 0, 6, 12; an absent type has its count 0 and no record."""
    d = light_defines({"point": 2, "directional": 3, "spot": 1}, shadows=False)
    assert (d["POINT_TEXELS"], d["DIR_TEXELS"], d["SPOT_TEXELS"]) == ("3", "2", "4")
    assert (d["POINT_BASE"], d["DIR_BASE"], d["SPOT_BASE"]) == ("0", "6", "12")
    assert d["NUM_RECT_LIGHTS"] == d["NUM_DISK_LIGHTS"] == "0" and "RECT_BASE" not in d
    assert (d["NUM_LIGHTS"], d["NUM_TILED_LIGHTS"], d["NUM_AREA_LIGHTS"]) == ("6", "3", "0")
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


def test_pack_area_lights_by_hand():
    """rect and disk: (centre, edges), (radiance, 0), (normal, 0), (width half-axis, 0), (height
    half-axis, 0), into a space that scales by 2: the half-axes keep the scale, the normal is unit."""
    to_space = np.array([[2.0, 0, 0, 1], [0, 2, 0, 2], [0, 0, 2, 3], [0, 0, 0, 1]])
    n, up = np.array([0.0, -1, 0]), np.array([0.0, 0, -1])
    rect = RectWorldLight(np.array([1.0, 1, 1]), np.array([0.0, 1, 0]), n, up, (2.0, 1.0))
    disk = DiskWorldLight(np.array([0.5, 0.5, 0.5]), np.array([0.0, 0, 0]), n, up, 0.25)
    expected = [
        [1, 4, 3, 4],  # rect: 2 (0, 1, 0) + (1, 2, 3); 4 edges
        [1, 1, 1, 0],
        [0, -1, 0, 0],
        [-2, 0, 0, 0],  # the width axis up x n = (-1, 0, 0), times 2 (the space) * 1 (half the width)
        [0, 0, -1, 0],  # height half-axis 2 * 0.5 * up
        [1, 2, 3, DiskWorldLight.EDGES],
        [0.5, 0.5, 0.5, 0],
        [0, -1, 0, 0],
        [-0.5, 0, 0, 0],  # the radius along both axes
        [0, 0, -0.5, 0],
    ]
    texels = pack_lights([disk, rect], to_space)
    np.testing.assert_allclose(texels[:10], expected, atol=1e-7)
    assert texels_needed({"rect": 2, "disk": 1}) == 15


def test_an_area_light_follows_its_parent():
    """Forward kinematics: a parent turned 90 degrees about x and scaled by 2 turns the normal and
    the up, moves the centre and doubles the size (and a disk's radius)."""
    text = """
lights:
  - {type: rect, parent: rig, position: [0, 1, 0], direction: [0, -1, 0], up: [0, 0, -1], size: [1, 0.5]}
  - {type: disk, parent: rig, position: [0, 1, 0], direction: [0, -1, 0], up: [0, 0, -1], radius: 0.5}
objects: [{name: rig, mesh: null, rotate: [90, 0, 0], scale: 2}, {mesh: sphere}]
"""
    rect, disk = resolve(scene_from_text(text)).lights
    for li in (rect, disk):
        np.testing.assert_allclose(li.position, [0, 0, 2], atol=1e-12)
        np.testing.assert_allclose(li.direction, [0, 0, -1], atol=1e-12)
        np.testing.assert_allclose(li.up, [0, 1, 0], atol=1e-12)
    np.testing.assert_allclose(rect.size, (2, 1))
    assert abs(disk.radius - 1.0) < 1e-12
