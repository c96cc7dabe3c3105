"""A directional map fitted to a huge scene: its texels cover so much world the shadow dissolves.

The orthographic map is fitted to every object's bounding box (render/shadow_fit.py), so a floor
of half-width 500 under a sphere of radius 1 spreads 2048 texels over 1000 units: 0.66 world units
a texel, more than half the sphere's radius. Measured on llvmpipe (384x384):

    floor half-width | resolution | texel (world units) | IoU   | edge error (px)
    4                | 2048       | 0.0053              | 0.995 | 0.09
    50               | 2048       | 0.066               | 0.931 | 1.19
    500              | 2048       | 0.66                | 0.000 | 16.8
    500              | 8192       | 0.16                | 0.862 | 2.53

``render --explain`` states the texel size in world units, so the cause is shown; the guards are
shadow.resolution (four times the texels: the shadow back) and a smaller floor. Fitting the map
to the camera's view alone (or cascades) is the real cure, not built yet.
"""

from __future__ import annotations

from lighthouse.render.explain import explain
from lighthouse.render.shadow_fit import shadow_layout
from tests.shadow_helpers import measure, scene_text, shadow_setting


def test_a_huge_floor_dissolves_the_shadow_and_resolution_brings_it_back(session):
    huge = measure(session, scene_text(size=384, floor=500))
    texel = shadow_layout(huge.scene).views[0].texel
    # The floor's 1000 x 1000 seen along the light: at least its side, at most its diagonal a map.
    assert 1000 / 2048 <= texel <= 1000 * 2**0.5 * 1.01 / 2048
    assert huge.iou <= 0.2  # measured 0
    assert any(f"{texel:.3g} world units a texel" in line for line in explain(huge.scene))
    finer = measure(session, scene_text(shadow=shadow_setting(resolution=8192), size=384, floor=500))
    assert finer.iou >= 0.8  # measured 0.862
