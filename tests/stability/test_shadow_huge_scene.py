"""A directional map over a huge scene: its texels cover so much world the shadow dissolves.

The orthographic map is fitted to the receivers in view, cut to the view volume's box across the
light, and to the casters over them (frame/shadow_fit.py). A floor of half-width 500 seen out to
the far plane still puts hundreds of units in one map: 2048 texels over ~1000 units along its
diagonal, 0.48 world units a texel, half the sphere's radius. Measured on llvmpipe (384x384; the
whole-scene fit before it in brackets):

    floor half-width | resolution | texel (world units) | IoU            | edge error (px)
    4                | 2048       | 0.0049 (0.0053)     | 0.995 (0.995)  | 0.08 (0.09)
    50               | 2048       | 0.055 (0.066)       | 0.952 (0.931)  | 0.83 (1.19)
    500              | 2048       | 0.48 (0.66)         | 0.586 (0.000)  | 7.1 (16.8)
    500              | 8192       | 0.12 (0.16)         | 0.891 (0.862)  | 1.95 (2.53)

``render --explain`` states the texel size in world units, so the cause is shown; the guards are
shadow.resolution (four times the texels: the shadow back) and a smaller floor. Cascades (a map
for each range of depth in view) are the real cure, not built yet.
"""

from __future__ import annotations

from lighthouse.frame.explain import explain
from lighthouse.frame.shadow_fit import shadow_layout
from tests.shadow_helpers import measure, scene_text, shadow_setting


def test_a_huge_floor_dissolves_the_shadow_and_resolution_brings_it_back(session):
    huge = measure(session, scene_text(size=384, floor=500))
    texel = shadow_layout(huge.scene).views[0].texel
    # Fitted to the view: less than the whole floor's 1000 (its side) a map, but still hundreds.
    assert 0.3 < texel < 1000 / 2048  # measured 0.48
    assert huge.iou <= 0.7  # measured 0.586
    assert any(f"{texel:.3g} world units a texel" in line for line in explain(huge.scene))
    finer = measure(session, scene_text(shadow=shadow_setting(resolution=8192), size=384, floor=500))
    assert finer.iou >= 0.85  # measured 0.891
