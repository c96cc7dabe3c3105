"""A directional map over a huge scene: one map's texels cover so much world the shadow dissolves;
cascades (shadow.cascades, frame/cascades.py) bring it back.

One orthographic map is fitted to the receivers in view, cut to the view volume's box across the
light, and to the casters over them (frame/shadow_fit.py). A floor of half-width 500 seen out to
the far plane still puts hundreds of units in it: 2048 texels over ~1000 units along its
diagonal, 0.48 world units a texel, half the sphere's radius. The default (cascades: auto) takes
one map a decade of the depth in view, each fitted to its slice. Measured on llvmpipe (384x384):

    floor half-width | cascades      | resolution | texels (world units)   | IoU   | edge (px)
    4                | auto: 1       | 2048       | 0.0049                 | 0.995 | 0.08
    50               | 1             | 2048       | 0.055                  | 0.952 | 0.83
    50               | auto: 2       | 1024 each  | 0.013, 0.069           | 0.986 | 0.24
    500              | 1             | 2048       | 0.48                   | 0.586 | 7.1
    500              | 1             | 8192       | 0.12                   | 0.891 | 1.95
    500              | auto: 3       | 1024 each  | 0.038, 0.128, 0.59     | 0.965 | 0.60

``render --explain`` states each map's texel size in world units, so the cause is shown.
"""

from __future__ import annotations

from lighthouse.frame.explain import explain
from lighthouse.frame.shadow_fit import shadow_layout
from tests.shadow_helpers import measure, scene_text, shadow_setting


def test_a_huge_floor_dissolves_one_maps_shadow_and_resolution_brings_some_back(session):
    huge = measure(session, scene_text(shadow=shadow_setting(cascades=1), size=384, floor=500))
    texel = shadow_layout(huge.scene).views[0].texel
    # Fitted to the view: less than the whole floor's 1000 (its side) a map, but still hundreds.
    assert 0.3 < texel < 1000 / 2048  # measured 0.48
    assert huge.iou <= 0.7  # measured 0.586
    assert any(f"{texel:.3g} world units a texel" in line for line in explain(huge.scene))
    finer = measure(
        session, scene_text(shadow=shadow_setting(cascades=1, resolution=8192), size=384, floor=500)
    )
    assert finer.iou >= 0.85  # measured 0.891


def test_the_default_cascades_keep_the_shadow_on_a_huge_floor(session):
    m = measure(session, scene_text(size=384, floor=500))
    views = shadow_layout(m.scene).views
    assert len(views) == 3 and views[0].texel < 0.05  # measured 0.038: 13 times finer than one map
    assert m.iou >= 0.95 and m.edge_px <= 0.8  # measured 0.965 and 0.60
