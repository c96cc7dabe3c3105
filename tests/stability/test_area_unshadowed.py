"""Area lights are drawn unshadowed: what that leaves out, measured against the exact reference's
sampled visibility (lighthouse.exact.rays.area_visibility: 8 x 8 cells over the emitter, each
segment to the surface ray-cast against the scene's spheres and planes).

A sphere of radius 0.5 with its bottom 0.3 above a floor, a rect light of 1.2 x 0.8 at 2.2 over
the floor, Lambert, 192x192. The shadow the light should cast under the sphere (its umbra and
penumbra) is what lighthouse does not draw: measured on llvmpipe, the floor is up to 56 steps too
bright there and 19% of its pixels more than one step (2.8% of it in the umbra, where the sphere
hides the whole light), against an RMSE under a quarter step for the unshadowed light itself (the
render is exact but for the shadow). The 8 x 8 sampling is within 2.5 steps of 32 x 32 at its worst
pixel (0.2 step RMSE). The guard is the
statement (README, docs/conventions.md: area lights cast no shadow) and this measure: a scene that
needs an area light's shadow must not take the render as exact. Soft shadows for area lights
(e.g. PCSS) are issue #15's next step.
"""

from __future__ import annotations

import numpy as np

from lighthouse.exact.rays import area_visibility
from lighthouse.exact.scene import reference_image, reference_inputs
from lighthouse.scene import resolve, scene_from_text
from tests.helpers import STEP

SCENE = """
camera: {position: [0, 3.2, 3.6], target: [0, 0.3, 0]}
lights: [{type: rect, position: [0.3, 2.2, 0.2], direction: [0, -1, 0], up: [0, 0, -1], size: [1.2, 0.8], intensity: 1.5}]
objects:
  - {name: floor, mesh: plane, scale: 6, material: {color: [0.8, 0.8, 0.8], ka: 0}}
  - {name: ball, mesh: sphere, translate: [0, 0.8, 0], scale: 0.5, material: {color: [0.8, 0.5, 0.3], ka: 0}}
shading: {model: lambert}
render: {size: [192, 192], background: [0, 0, 0, 0]}
"""


def test_leaving_an_area_light_unshadowed_measured(session):
    scene = resolve(scene_from_text(SCENE))
    img, ref = session.render(scene), reference_image(scene)
    _, objects, lights = reference_inputs(scene)
    floor = ref.mask & (ref.object_index == 0) & (img[..., 3] > 0.99)
    assert floor.sum() > 5000
    inverses = [np.linalg.inv(o.matrix) for o in objects]
    share = np.ones(ref.mask.shape)
    share[floor] = area_visibility(objects, inverses, ref.position[floor], ref.normal[floor], lights[0])
    shadowed = ref.rgba[..., :3] * share[..., None]  # Lambert, ka 0: the light's term scales
    unshadowed_err = np.abs(img[..., :3] - ref.rgba[..., :3])[floor].max(axis=-1)
    missing = (img[..., :3] - shadowed)[floor].max(axis=-1) / STEP
    # The render is the unshadowed light, exactly: the error is only the shadow left out.
    assert np.sqrt(np.mean(unshadowed_err**2)) < 0.25 * STEP
    umbra = (share[floor] < 0.05).mean()
    assert umbra > 0.005  # the sphere does hide the whole light from part of the floor
    assert missing.max() > 40  # the failure, measured: see the module's docstring
    assert 0.02 < (missing > 1).mean() < 0.5
