"""A light inside an object: exactly, nothing outside it is lit; a shadow map must agree.

A point light at the centre of a closed sphere over the floor: every ray from the floor toward the
light meets the sphere, so the exact floor is dark everywhere (the reference's shadow rays), and
without shadows the light would shine through the sphere onto all of it. The cube map sees the
sphere's inside in every direction, because the shadow pass draws both faces (no culling: the
guard), so the whole floor is shadowed. Measured on llvmpipe (256x256): IoU 1.0 over all
44078 floor pixels.
"""

from __future__ import annotations

from tests.shadow_helpers import measure, scene_text

INSIDE = "{type: point, position: [0, 1.2, 0], shadow: true}"


def test_a_light_inside_a_sphere_lights_nothing_outside(session):
    m = measure(session, scene_text(INSIDE, size=256, height=1.2))
    floor = m.ref.object_index == 1
    assert m.shadowed >= 0.95 * floor.sum()  # exactly: all of it (bar the pixels too dim to judge)
    assert m.iou == 1.0
    assert m.image[..., :3][floor].max() == 0.0  # not merely dark: no light at all
