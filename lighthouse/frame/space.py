"""Lights and the eye moved into an object's lighting space with the inverse matrices.

World space is the scene as resolved; eye space applies the view matrix V = M_eye^-1; object
space applies M_object^-1 (the object is the new origin). Normals go with the inverse transpose.
Screen space lights in eye coordinates too (positions rebuilt per pixel from the geometry buffer's
depth and the inverse projection), so its lights and eye are eye space's.
"""

from __future__ import annotations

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
    if space in ("eye", "screen"):
        return LightingSpace(view, view @ node.matrix, 1.0)
    inverse = np.linalg.inv(node.matrix)
    # Exact for uniform scale; under non-uniform scale object space is wrong anyway (and warned).
    return LightingSpace(inverse, np.eye(4), maths.uniform_scale_factor(node.matrix))
