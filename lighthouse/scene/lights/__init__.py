"""The light types: one table, in the light texture's order, that everything naming a light type
reads (scene keys, validation, world lights, the light texture, the GLSL defines and chunks, the
shadow maps, the tiles, ``--explain``, the benchmark). Adding a type is its module here (its scene
struct, world light and entry), its GLSL chunk (glsl/lights/) and its exact formula (exact/), and
its line below (docs/contributing.md)."""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from lighthouse.scene.lights import directional, disk, point, rect, spot
from lighthouse.scene.lights.entry import LightType
from lighthouse.scene.lights.world import WorldLight

TABLE: dict[str, LightType] = {
    t.name: t for t in (point.TYPE, directional.TYPE, spot.TYPE, rect.TYPE, disk.TYPE)
}
# Where a scene has no light: one white point light at the camera (resolve.py).
DEFAULT = point.TYPE


def default_light(position: np.ndarray) -> WorldLight:
    return DEFAULT.world(np.ones(3), position, (1.0, 0.0, 0.0))


def world_light(light, parent: np.ndarray | None) -> WorldLight:
    """A scene light in world space, carried by its parent's world matrix where it has one."""
    return TABLE[light.type].world.from_scene(light, parent)


def shadow_views(light) -> int:
    """The views a scene or world light's shadow map takes at the least (0: it casts none): a
    directional light's cascades as written (auto: 1, and more as the other lights leave room:
    frame/shadow_fit.py), a type's own views otherwise."""
    kind = TABLE[light.type]
    given = getattr(light, "shadow", None)
    if given in (None, False) or kind.shadow is None:
        return 0
    if kind.shadow.count_field is not None:
        cascades = getattr(given, "cascades", "auto")
        return 1 if cascades == "auto" else int(cascades)
    return kind.shadow.views


def check_limits(scene_lights, placed: Sequence[WorldLight | None], src) -> None:
    """Raise ``src``'s located error for the first light of ``placed`` (the world lights of
    ``scene_lights``, None where not yet placed) that the shaders cannot compute in float32."""
    for i, (light, world) in enumerate(zip(scene_lights, placed, strict=True)):
        problem = None if world is None else world.limit_problem(light.parent is not None)
        if problem is not None:
            raise src.error(("lights", i, problem[0]), problem[1])
