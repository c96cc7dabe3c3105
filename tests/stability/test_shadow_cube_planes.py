"""The near and far planes of a point light's cube map (and a spot light's view).

Hardware perspective depth spends its precision near the near plane, which forces the classic
trade: a small near for close casters, a large one for precision far away. The spot and point
maps here keep the radial distance over far instead (shadow/depth.frag), linear, so 24 bits
resolve far / 2^24 everywhere and near only clips: it is fitted as 1e-4 of far
(shadow_fit.NEAR_FRACTION). What a large near does, measured on llvmpipe (256x256): a sphere of
radius 0.3 whose top is 0.3 below a point light (far 6.3),

    near           | IoU of its shadow
    1e-4 far       | 0.998
    0.1 far (0.63) | 0.666  (the caster's part nearer than near is clipped: light leaks)

and the acne of the floor is the same at both (radial depth does not depend on near).
"""

from __future__ import annotations

from lighthouse.frame import shadow_fit
from tests.shadow_helpers import measure, scene_text

CLOSE = "{type: point, position: [0, 2.6, 0], shadow: true}"


def _close_caster() -> str:
    text = scene_text(CLOSE, size=256, height=2.0)
    return text.replace("mesh: sphere, detail: 64,", "mesh: sphere, detail: 64, scale: 0.3,")


def test_a_far_near_plane_clips_a_close_caster(session, monkeypatch):
    fitted = measure(session, _close_caster())
    assert fitted.iou >= 0.98  # measured 0.998
    monkeypatch.setattr(shadow_fit, "NEAR_FRACTION", 0.1)
    clipped = measure(session, _close_caster())
    assert clipped.iou <= 0.8  # measured 0.666
    assert abs(clipped.acne - fitted.acne) <= 0.002  # radial depth: the near plane costs no precision
