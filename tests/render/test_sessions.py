"""GPU state across a run: contexts side by side in one process, MSAA, and reuse of resources."""

from __future__ import annotations

import numpy as np

from lighthouse.frame import Renderer
from lighthouse.scene import resolve, scene_from_text

SCENE = "objects: [{mesh: sphere, detail: 16}]\nrender: {size: [64, 64], background: [0, 0, 0, 0]}"


def test_a_second_session_in_the_same_process_does_not_disturb_the_first(session):
    scene = resolve(scene_from_text(SCENE))
    before = session.render(scene)
    for backend in ("egl", "osmesa"):
        with Renderer(backend) as other:
            np.testing.assert_array_equal(other.render(scene), before)
    np.testing.assert_array_equal(session.render(scene), before)  # the first context is made current again


def test_msaa_gives_fractional_coverage_at_the_silhouette(session):
    one = session.render(resolve(scene_from_text(SCENE)))
    four = session.render(
        resolve(scene_from_text(SCENE.replace("size: [64, 64]", "size: [64, 64], samples: 4")))
    )
    assert set(np.unique(one[..., 3])) <= {0.0, 1.0}
    partial = (four[..., 3] > 0) & (four[..., 3] < 1)
    assert partial.sum() > 20  # the edge is antialiased
    interior = (one[..., 3] == 1) & (four[..., 3] == 1)
    assert np.abs(four - one)[interior].max() < 0.05  # and inside, the image is the same
