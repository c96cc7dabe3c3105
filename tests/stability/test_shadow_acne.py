"""Shadow acne: a surface shadowing itself where its own depth in the map is compared with itself.

A texel of the map holds the depth at its centre; a receiver point elsewhere in the texel lies up
to half a texel times tan(angle of the light to the normal) deeper, so without a bias about half
of a sloped floor's pixels fall in their own shadow, in stripes. The guard is the bias, in texels
of the map at the receiver: the slope term (slope_bias times tan, clamped at 10, times the PCF
kernel's reach) and the normal offset. Measured on llvmpipe (384x384, the floor lit at 66 degrees
from its normal, 2048 texels), exactly lit floor pixels more than two 8-bit steps too dark:

    bias / slope / normal offset | none  | pcf 3 | pcf 5
    0 / 0 / 0                    | 50%   | 100%  | 100%
    0.5 / 0 / 0                  | 28%   | 100%  | 100%
    0 / 0 / 1                    | 0.03% | 41%   | 100%
    0 / 1 / 0                    | 0.01% | 0.08% | 0.19%
    0.5 / 1 / 1 (the defaults)   | 0.03% | 0.10% | 0.22%

The slope term is what removes it at every kernel; the defaults keep it near 0.1%, under the
issue's 0.5%.
"""

from __future__ import annotations

import pytest

from tests.shadow_helpers import measure, scene_text, shadow_setting

GRAZING = "{{type: directional, direction: [-1, -0.45, -0.3], shadow: {shadow}}}"


@pytest.mark.parametrize("kernel", [1, 3])
def test_no_bias_is_acne_and_the_slope_bias_removes_it(session, kernel):
    f = "none" if kernel == 1 else "pcf"
    bare = measure(
        session,
        scene_text(
            GRAZING.format(
                shadow=shadow_setting(filter=f, kernel=kernel, bias=0, slope_bias=0, normal_offset=0)
            ),
            size=384,
        ),
    )
    assert bare.acne >= 0.4, bare.acne  # measured 50% (none), 100% (pcf 3)
    guarded = measure(
        session, scene_text(GRAZING.format(shadow=shadow_setting(filter=f, kernel=kernel)), size=384)
    )
    assert guarded.acne <= 0.005, guarded.acne  # measured 0.03%, 0.10%
    assert guarded.iou >= 0.99 > bare.iou  # the acne is what broke the shadow's shape


def test_a_normal_offset_alone_is_not_enough_for_a_wide_kernel(session):
    # The normal offset lifts the lookup a texel, but a 5-texel kernel reaches 2 texels away, where
    # the grazing floor is deeper than the lift: acne again (measured 100%).
    text = scene_text(
        GRAZING.format(shadow=shadow_setting(kernel=5, bias=0, slope_bias=0, normal_offset=1)), size=384
    )
    assert measure(session, text).acne >= 0.5
