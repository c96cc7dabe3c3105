"""Aliasing: the shadow's edge follows the map's texels, so its error grows as the texels do.

The sphere's shadow on the floor at 384x384, filter none and pcf 3, the edge's mean distance from
the exact one in pixels (the regions' symmetric difference over the exact boundary's length).
Measured on llvmpipe:

    resolution | 64   | 128  | 256  | 512  | 1024 | 2048
    none       | 3.48 | 1.42 | 0.75 | 0.37 | 0.16 | 0.10
    pcf 3      | 3.68 | 1.55 | 0.77 | 0.33 | 0.16 | 0.09

Halving the texel halves the error until it reaches the image's own pixels. PCF does not move the
half-way edge (it averages symmetric comparisons); it turns the texels' stair steps into a ramp.
The guard is the resolution: the default, 2048, puts the edge within a tenth of a pixel here.
"""

from __future__ import annotations

from tests.shadow_helpers import measure, scene_text, shadow_setting


def test_the_edge_error_halves_with_the_texel(session):
    coarse = measure(session, scene_text(shadow=shadow_setting(filter="none", resolution=128), size=384))
    fine = measure(session, scene_text(shadow=shadow_setting(filter="none", resolution=512), size=384))
    default = measure(session, scene_text(size=384))
    assert coarse.edge_px >= 1.0  # measured 1.42
    assert 0.15 <= fine.edge_px / coarse.edge_px <= 0.4  # a quarter of the texel: measured 0.26
    assert default.edge_px <= 0.2 and default.iou >= 0.99  # measured 0.09, 0.995
