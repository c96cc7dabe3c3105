"""Peter-panning: a depth bias large enough detaches the shadow from the caster's contact line.

A wall stands on the floor, its shadow cast toward the camera by a low light. The bias moves each
receiver toward the light by (bias + slope terms) texels, so next to the contact line, where the
wall is within that depth of the floor, the floor comes out lit: a gap between the wall and its
shadow. Measured on llvmpipe (384x384), the gap in pixels, the median over the wall's base:

    resolution | bias 0.5 (default) | bias 2 | bias 8 | bias 32
    512        | 1                  | 2      | 4      | 13
    2048       | 0                  | 0      | 1      | 3

The biases are in texels, so the gap shrinks with the texels; the defaults (bias 0.5, slope 1,
normal offset 1) keep it within a pixel at the default resolution, 2048.
"""

from __future__ import annotations

from bench.scenes.shadows import contact_gap, wall_text
from tests.shadow_helpers import measure, shadow_setting


def test_a_large_bias_lifts_the_shadow_off_the_contact(session):
    lifted = measure(session, wall_text(shadow_setting(resolution=512, bias=32)))
    assert contact_gap(lifted) >= 8  # measured 13 pixels
    low = measure(session, wall_text(shadow_setting(resolution=512)))
    assert contact_gap(low) <= 2  # measured 1
    default = measure(session, wall_text("true"))
    assert contact_gap(default) <= 1 and default.iou >= 0.99  # measured 0 pixels, IoU 0.999
