"""The cascades' scene (shadow.cascades): a floor of 200 units seen from 1.5 units up, three
spheres at 5, 13 and 30 units, lit from above at a slant, and the IoU of each sphere's shadow
apart; tests/stability/test_shadow_cascades.py asserts its figures, bench/cascades.py charts them."""

from __future__ import annotations

from scipy import ndimage

FLOOR_INDEX = 3  # the floor's object index (the shadows are measured on it)

WHITE = "{color: [1, 1, 1], ka: 0, kd: 1, ks: 0}"
FLOOR = f"""
camera: {{position: [{{x}}, 1.5, 0], target: [{{x}}, 0, -10], fov: 60}}
lights: [{{type: directional, direction: [-0.6, -1, -0.3], shadow: {{shadow}}}}]
objects:
  - {{mesh: sphere, detail: 64, translate: [2, 1, -5], material: {WHITE}}}
  - {{mesh: sphere, detail: 64, translate: [0.5, 1, -13], material: {WHITE}}}
  - {{mesh: sphere, detail: 64, translate: [-7, 1, -30], material: {WHITE}}}
  - {{mesh: plane, detail: 32, scale: 100, material: {WHITE}}}
shading: {{model: lambert}}
render: {{size: [512, 512], background: [0, 0, 0, 0]}}
"""


def floor(shadow: str = "true", x: float = 0.0) -> str:
    return FLOOR.replace("{x}", repr(x)).replace("{shadow}", shadow)


def each_shadow(m) -> list[float]:
    """The IoU within each sphere's shadow (the regions of either image's shadow, apart on the
    floor), nearest (largest) first."""
    regions, n = ndimage.label(ndimage.binary_dilation(m.ref_shadow | m.gl_shadow, iterations=2))
    out = []
    for k in range(1, n + 1):
        r = regions == k
        exact, drawn = m.ref_shadow & r, m.gl_shadow & r
        if exact.sum() >= 20:
            out.append((exact.sum(), (exact & drawn).sum() / (exact | drawn).sum()))
    return [iou for _, iou in sorted(out, reverse=True)]
