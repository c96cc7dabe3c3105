"""Cascaded shadow maps (shadow.cascades; frame/cascades.py) for a directional light over a floor
seen to the horizon: one map stretched over the whole view, or one map a slice of its depth.

The scene: a floor of 200 units seen from 1.5 units up, three spheres at 5, 13 and 30 units,
lit from above at a slant; the shadows measured against the reference's shadow rays
(bench/scenes/shadows.py: IoU of the shadowed regions, acne among the exactly lit pixels), and
the frame's time over the unshadowed frame's. Measured on llvmpipe at 512 x 512:

    cascades                 | texels (world units)   | IoU   | near, mid, far sphere | acne  | time
    1 (2048)                 | 0.102                  | 0.914 | 0.914, 0.920, 0.909   | 1.57% | 5.0x
    auto: 3 x 1024 (split 0.9)| 0.0080, 0.0284, 0.179 | 0.991 | 0.992, 0.977, 0.969   | 0.14% | 6.2x
    3 x 2048                 | 0.0040, 0.0142, 0.0894 | 0.995 | 0.995, 0.992, 0.969   | 0.06% | 14x
    3 x 1024, split 0.75     | 0.0173, 0.0422, 0.176  | 0.985 | 0.984, 0.990, 1.0     | 0.23% |
    3 x 1024, split 0.5      | 0.0326, 0.0653, 0.172  | 0.971 | 0.971, 0.970, 0.969   | 0.44% |
    4 x 1024                 | 0.0057 ... 0.176       | 0.987 | 0.988, 0.982, 0.969   | 0.20% |

(the far sphere's shadow is 32 pixels: one pixel is 3% of its IoU). One map of 1024 took 3.8x."""

from __future__ import annotations

import itertools

import numpy as np
import pytest

from bench.scenes.cascades import each_shadow, floor
from lighthouse.errors import SceneError
from lighthouse.frame.explain import explain
from lighthouse.frame.shadow_fit import shadow_layout
from lighthouse.scene import resolve, scene_from_text
from lighthouse.scene.shadow_cascades import count, split_depths
from tests.shadow_helpers import measure, scene_text


@pytest.fixture(scope="module")
def by_default(session):
    return measure(session, floor(), floor_index=3)


def test_the_default_cascades_bring_every_spheres_shadow_back(session, by_default):
    layout = shadow_layout(by_default.scene)
    assert len(layout.views) == 3  # auto: the floor spans 2.4 decades of depth in view
    assert by_default.iou >= 0.95  # measured 0.991
    shadows = each_shadow(by_default)
    assert len(shadows) == 3 and min(shadows) >= 0.9, shadows  # measured 0.992, 0.977, 0.969
    assert by_default.acne <= 0.005  # measured 0.0014
    one = measure(session, floor("{cascades: 1}"), floor_index=3)
    assert len(shadow_layout(one.scene).views) == 1
    assert one.iou < 0.93 and one.acne > 0.01  # measured 0.914 and 1.6%: the texels 13x the nearest cascade's


def test_the_nearest_cascade_has_the_finest_texels_and_the_last_reaches_the_farthest_receiver(by_default):
    views = shadow_layout(by_default.scene).views
    texels = [v.texel for v in views]
    assert texels == sorted(texels) and texels[-1] > 10 * texels[0]  # measured 0.0080 to 0.179
    assert {v.resolution for v in views} == {1024}  # a cascade's default
    ends = [v.depths for v in views]
    assert all(a[1] == b[0] for a, b in itertools.pairwise(ends))  # the slices meet
    # the receivers' far edge: the floor's corner at 100 units along the view, less the eye's 1.5 up
    assert ends[-1][1] == pytest.approx(99.1, abs=0.1)
    text = "\n".join(explain(by_default.scene))
    assert "3 cascades to view depths" in text and f"texels {texels[0]:.3g}, " in text


def test_auto_takes_one_map_where_the_scene_is_seen_whole():
    """The sphere over a small floor (the other shadow tests' scene): depths within a decade."""
    scene = resolve(scene_from_text(scene_text()))
    assert len(shadow_layout(scene).views) == 1
    two = resolve(scene_from_text(scene_text(shadow="{cascades: 2}")))
    assert [v.depths is not None for v in shadow_layout(two).views] == [True, True]


def test_the_splits_follow_the_practical_scheme():
    """lambda 0: uniform; 1: logarithmic (each slice the same depth ratio); between, the mix."""
    np.testing.assert_allclose(split_depths(1, 100, 2, 0.0), [1, 50.5, 100])
    np.testing.assert_allclose(split_depths(1, 100, 2, 1.0), [1, 10, 100])
    np.testing.assert_allclose(split_depths(1, 100, 2, 0.9), [1, 0.9 * 10 + 0.1 * 50.5, 100])
    assert [count("auto", 1, r) for r in (5, 10, 11, 100, 1e3, 1e9)] == [1, 1, 2, 2, 3, 4]
    assert count(2, 1, 1e9) == 2


def test_a_sub_texel_move_of_the_camera_keeps_every_cascades_texels_in_place():
    """Snapping: each map's texel grid stays where it was in the world, the camera moved by 0.3 of
    the finest texel: a fixed point falls on the same texel coordinate up to a whole number."""
    a = shadow_layout(resolve(scene_from_text(floor())))
    b = shadow_layout(resolve(scene_from_text(floor(x=0.3 * a.views[0].texel))))
    point = np.array([1.0, 0.0, -7.0, 1.0])
    for va, vb in zip(a.views, b.views, strict=True):
        assert va.texel == vb.texel
        ta = (va.matrix @ point)[:2] * va.resolution / 2
        tb = (vb.matrix @ point)[:2] * vb.resolution / 2
        np.testing.assert_allclose(tb - ta, np.round(tb - ta), atol=1e-6)


def test_a_sub_texel_move_of_the_camera_changes_almost_no_shadow_pixel(session, by_default):
    """Shimmer: the pixels where the render's shadow disagrees with the reference's change, from
    one frame to the next, on at most 0.1% of the image (measured 0.013%)."""
    moved = measure(session, floor(x=0.3 * shadow_layout(by_default.scene).views[0].texel), floor_index=3)
    before = by_default.gl_shadow ^ by_default.ref_shadow
    after = moved.gl_shadow ^ moved.ref_shadow
    assert (before ^ after).mean() <= 0.001


def test_auto_leaves_room_in_the_atlas_and_the_arrays():
    """A map of 8192^2 is a quarter of the atlas's budget alone: auto takes one cascade."""
    scene = resolve(scene_from_text(floor("{resolution: 8192}")))
    assert len(shadow_layout(scene).views) == 1


def test_cascades_on_a_spot_light_is_a_located_error():
    text = scene_text(light="spot", shadow="{cascades: 2}")
    with pytest.raises(SceneError) as exc:
        resolve(scene_from_text(text))
    assert "lights[0].shadow.cascades" in str(exc.value)
    assert "a spot light's map has no cascades (directional lights only), got 2" in str(exc.value)


@pytest.mark.parametrize("space", ["eye", "screen"])
def test_every_space_reads_the_cascades(session, space):
    """The lookup goes back to world space from any lighting space; screen space's lighting pass
    reads the same light record (the cascades' number) and maps."""
    text = floor().replace("shading: {model: lambert}", f"shading: {{model: lambert, space: {space}}}")
    m = measure(session, text, floor_index=3)
    assert len(shadow_layout(m.scene).views) == 3
    assert m.iou >= 0.95 and m.acne <= 0.005  # measured as in world space
