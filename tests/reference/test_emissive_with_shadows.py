"""An emissive surface lit by a shadowed light gives off its emission once. The reference adds each
shadowed light's term apart (times its visibility), and that term carried the material's emission
with it: a point seen by two shadowed lights glowed three times over (the renderer, once). Checked
by the reference against itself: the same scene with its lights unshadowed and nothing to shadow
is the same image, and the renderer agrees."""

from __future__ import annotations

import numpy as np

from lighthouse.exact.scene import reference_image
from lighthouse.scene import resolve, scene_from_text

SCENE = """
camera: {{position: [0, 0, 3], target: [0, 0, 0]}}
lights:
  - {{type: directional, direction: [-1, -1, -1], shadow: {shadow}}}
  - {{type: directional, direction: [1, -1, -1], shadow: {shadow}}}
objects: [{{mesh: sphere, material: {{emissive: [0.3, 0.2, 0.1]}}}}]
render: {{size: [32, 32]}}
"""


def test_a_glowing_sphere_glows_once_whatever_its_lights_shadows(session):
    shadowed = resolve(scene_from_text(SCENE.format(shadow="true")))
    plain = resolve(scene_from_text(SCENE.format(shadow="false")))
    a, b = reference_image(shadowed), reference_image(plain)
    inside = (a.mask & b.mask).reshape(-1)
    # A lone sphere shadows only its own far side, where N.L <= 0 adds nothing anyway.
    np.testing.assert_allclose(a.rgba.reshape(-1, 4)[inside], b.rgba.reshape(-1, 4)[inside], atol=1e-12)
    img = session.render(shadowed)[..., :3].reshape(-1, 3)
    # measured: a median of 8.5e-4 from the reference (the tessellated sphere's normals), where a
    # second glow would add 0.3
    assert np.median(np.abs(img[inside] - a.rgba.reshape(-1, 4)[inside, :3])) < 3e-3
