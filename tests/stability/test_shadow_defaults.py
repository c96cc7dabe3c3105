"""Each shadow default pinned by what it does, not by a schema snapshot: moved either way, the
acne, the detached contact or the edge error it was chosen against comes back.

Measured on llvmpipe at 384x384 (bench/scenes/shadows.py's scenes: the sphere over the
floor, the grazing floor of test_shadow_acne.py, the wall of test_shadow_peter_panning.py, a spot
straight down for a face-on floor). acne: exactly lit floor pixels more than two steps too dark;
edge: pixels of the exact shadow's outline the render gets wrong, per outline pixel; gap: the
wall's shadow detached from its base, pixels (at a 512-texel map, where the biases show):

    setting            | grazing acne | grazing edge | gap (512) | point acne | point edge | face-on acne
    defaults           | 0.11%        | 0.058        | 1         | 0.151%     | 0.201      | 0.06%
    filter none        | 0.03%        | 0.077        | 0         |            |            |
    kernel 1 / 5       | 0.03 / 0.22% | 0.077 / 0.060| 0 / 2     |            |            |
    resolution 1024    |              | 0.149        |           |            |            |
    resolution 4096    |              | 0.029        |           |            |            |
    point faces 512    |              |              |           | 0.274%     | 0.400      |
    point faces 2048   |              |              |           | 0.055%     | 0.107      |
    slope bias 0 / 2   | 19.5 / 0.11% |              | 0 / 2     |            |            |
    normal offset 0    | 0.08%        | 0.029        | 1         | 0.204%     | 0.068      | 0.09%
    normal offset 2    | 0.14%        | 0.127        | 1         | 0.13%      | 0.425      |
    bias 0             | 0.11%        | 0.058        | 1         | 0.151%     | 0.201      | 0.06%
    bias 0, offset 0   |              |              |           |            |            | 4.2%

What that says of each default: the slope bias is what removes the grazing acne, and twice it
detaches the contact; PCF 3 halves the hard edge's staircase against no filter or a 1-texel kernel,
where a 5-texel kernel doubles the acne and detaches the contact; 2048 texels (a point light's
faces 1024) sit between an edge error that doubles at half and a map four times the memory at
twice; the normal offset trades a point light's curved-receiver acne (a third more without it)
against the edge (which it shifts: 0.029 without it on the grazing floor, twice that with it). The
constant bias changes nothing measured here while the normal offset is on: the two are
redundant against a face-on floor's acne (either alone removes it, 4.2% with neither), so only
that pair is pinned.
"""

from __future__ import annotations

import pytest

from lighthouse.scene import shadow_filters as sf
from tests.shadow_helpers import measure, scene_text, shadow_setting
from tests.stability.test_shadow_acne import GRAZING

DOWN = "{{type: spot, position: [0.3, 5, 0.2], direction: [0, -1, 0], outer: 40, shadow: {shadow}}}"


def grazing(session, **keys):
    shadow = shadow_setting(**keys) if keys else "true"
    return measure(session, scene_text(GRAZING.format(shadow=shadow), size=384))


def point(session, **keys):
    return measure(session, scene_text("point", shadow=shadow_setting(**keys) if keys else "true", size=384))


def gap_at_512(session, drop: float = 0.6, **keys) -> float:
    from bench.scenes.shadows import contact_gap, wall_text

    return contact_gap(measure(session, wall_text(shadow_setting(resolution=512, **keys), drop=drop)))


@pytest.fixture(scope="module")
def defaults(session):
    return grazing(session), point(session), gap_at_512(session)


def test_the_defaults_are_the_ones_measured():
    assert (sf.DEFAULT_FILTER, sf.DEFAULT_KERNEL) == ("pcf", 3)
    assert (sf.DEFAULT_BIAS, sf.DEFAULT_SLOPE_BIAS, sf.DEFAULT_NORMAL_OFFSET) == (0.5, 1.0, 1.0)


def test_the_slope_bias_removes_grazing_acne_and_no_more(session, defaults):
    g, _, gap = defaults
    assert g.acne <= 0.002 and gap <= 1  # measured 0.11%, 1 pixel
    assert grazing(session, slope_bias=0).acne >= 0.1  # 19.5%: the acne
    assert gap_at_512(session, slope_bias=2 * sf.DEFAULT_SLOPE_BIAS) >= 2  # detached


def test_pcf_3_smooths_the_edge_that_a_wider_kernel_detaches(session, defaults):
    g, _, gap = defaults
    assert g.edge_px <= 0.068  # measured 0.058
    assert grazing(session, filter="none").edge_px >= 0.072  # 0.077: the staircase
    assert grazing(session, kernel=1).edge_px >= 0.072
    wide = grazing(session, kernel=5)
    assert wide.acne >= 1.6 * g.acne and gap_at_512(session, kernel=5) >= 2 > gap  # 0.22%, 2 pixels


def test_the_resolution_sits_between_a_doubled_edge_and_four_times_the_memory(session, defaults):
    g, p, _ = defaults
    assert 0.04 <= g.edge_px <= 0.1  # measured 0.058; 1024 texels: 0.149, 4096: 0.029
    assert grazing(session, resolution=1024).edge_px >= 2 * g.edge_px
    assert 0.15 <= p.edge_px <= 0.3  # a point light's faces, 1024: measured 0.201; 512: 0.400, 2048: 0.107
    assert point(session, resolution=512).edge_px >= 1.5 * p.edge_px


def test_the_normal_offset_trades_curved_acne_against_the_edge(session, defaults):
    g, p, _ = defaults
    assert point(session, normal_offset=0).acne >= 1.2 * p.acne  # 0.204% against 0.151%
    assert grazing(session, normal_offset=0).edge_px <= 0.6 * g.edge_px  # 0.029 against 0.058
    assert point(session, normal_offset=2).edge_px >= 1.5 * p.edge_px  # 0.425 against 0.201


def test_a_face_on_floor_needs_the_bias_or_the_normal_offset(session):
    def face_on(**keys):
        return measure(
            session, scene_text(DOWN.format(shadow=shadow_setting(**keys) if keys else "true"), size=384)
        )

    assert face_on(bias=0, normal_offset=0).acne >= 0.02  # 4.2%
    assert face_on().acne <= 0.002  # 0.06%
    assert face_on(bias=0).acne <= 0.002 and face_on(normal_offset=0).acne <= 0.002  # 0.06%, 0.09%


# The slope bias's clamp (glsl/lib/shadows.glsl SHADOW_SLOPE_CLAMP, shadow_filters.SLOPE_CLAMP) is
# no scene key: these figures were measured by editing the constant. The wall's light 2.3 degrees
# above the floor (drop 0.04: tan 25, past every clamp tried), the contact gap at a 512-texel map
# and the floor's acne at the default 2048 texels (at 384x384):
#     clamp       | 5     | 8     | 10 (default) | 12    | 20
#     gap (512)   | 3     | 5     | 7            | 8     | 13
#     acne (2048) | 18.6% | 0.88% | 0.34%        | 0.34% | 0.34%
# At 6 degrees (tan 10) and above every clamp gives the same image: the clamp is for grazing light.
GRAZING_DROP = 0.04


def test_the_slope_clamp_ends_the_acne_of_grazing_light_before_it_detaches_the_contact(session):
    from bench.scenes.shadows import wall_text

    assert measure(session, wall_text("true", drop=GRAZING_DROP)).acne <= 0.006  # 0.34%; clamp 8: 0.88%
    assert gap_at_512(session, drop=GRAZING_DROP) <= 7  # 7 pixels; clamp 12: 8
