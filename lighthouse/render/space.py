"""Lights and the eye moved into an object's lighting space with the inverse matrices.

World space is the scene as resolved; eye space applies the view matrix V = M_eye^-1; object
space applies M_object^-1 (the object is the new origin). Normals go with the inverse transpose.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from lighthouse import maths
from lighthouse.scene.resolve import Node, ResolvedScene


@dataclass(frozen=True, eq=False)
class LightingSpace:
    """What carries world quantities into the space, and the object's mesh there."""

    world_to_space: np.ndarray  # 4x4
    model_to_space: np.ndarray  # 4x4: object -> lighting space
    length_to_world: float  # so attenuation sees world distances

    def point(self, p) -> np.ndarray:
        return maths.transform_point(self.world_to_space, p)

    def direction(self, d) -> np.ndarray:
        """A direction (not a normal) carried into the space, unit length."""
        return maths.normalize(maths.transform_direction(self.world_to_space, d))


def lighting_space(scene: ResolvedScene, node: Node, view: np.ndarray) -> LightingSpace:
    space = node.shading.space
    if space == "world":
        return LightingSpace(np.eye(4), node.matrix, 1.0)
    if space == "eye":
        return LightingSpace(view, view @ node.matrix, 1.0)
    inverse = np.linalg.inv(node.matrix)
    # Exact for uniform scale; under non-uniform scale object space is wrong anyway (and warned).
    return LightingSpace(inverse, np.eye(4), maths.uniform_scale_factor(node.matrix))


def light_uniforms(scene: ResolvedScene, space: LightingSpace) -> dict[str, np.ndarray]:
    """The u_point_*, u_dir_*, u_spot_* arrays of lib/lights_pars.glsl, in ``space``."""
    by_type: dict[str, list] = {"point": [], "directional": [], "spot": []}
    for light in scene.lights:
        by_type[light.type].append(light)
    u: dict[str, np.ndarray] = {}
    if by_type["point"]:
        u["u_point_position"] = np.array([space.point(li.position) for li in by_type["point"]])
        u["u_point_radiance"] = np.array([li.radiance for li in by_type["point"]])
        u["u_point_attenuation"] = np.array([li.attenuation for li in by_type["point"]])
    if by_type["directional"]:
        u["u_dir_direction"] = np.array([space.direction(li.direction) for li in by_type["directional"]])
        u["u_dir_radiance"] = np.array([li.radiance for li in by_type["directional"]])
    if by_type["spot"]:
        spots = by_type["spot"]
        u["u_spot_position"] = np.array([space.point(li.position) for li in spots])
        u["u_spot_direction"] = np.array([space.direction(li.direction) for li in spots])
        u["u_spot_radiance"] = np.array([li.radiance for li in spots])
        u["u_spot_attenuation"] = np.array([li.attenuation for li in spots])
        u["u_spot_cos"] = np.array(
            [[math.cos(math.radians(li.inner)), math.cos(math.radians(li.outer))] for li in spots]
        )
    return u
