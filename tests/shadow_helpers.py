"""A sphere over a floor, shadowed, and how its shadow is measured against the exact reference.

The shadowed region is where the reference's (or the render's) floor is darker than half the
unshadowed reference there: with Lambert and no ambient a shadowed pixel is 0 exactly, a lit one
the full value, so half of it splits any filtered edge in the middle. Acne: exactly lit floor
pixels (the reference's shadowed value equals its unshadowed one) more than two 8-bit steps darker
than the reference in the sRGB encoding a PNG holds.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from lighthouse.output.encode import to_8bit
from lighthouse.reference_scene import reference_image
from lighthouse.scene import resolve, scene_from_text

WHITE = "{color: [1, 1, 1], ka: 0, kd: 1, ks: 0}"
LIGHTS = {
    "directional": "{{type: directional, direction: [-0.6, -1, -0.3], shadow: {shadow}}}",
    "spot": "{{type: spot, position: [1.5, 5, 1], direction: [-0.3, -1, -0.2], inner: 30, outer: 40, "
    "shadow: {shadow}}}",
    "point": "{{type: point, position: [1.5, 4, 1], shadow: {shadow}}}",
}
SCENE = """
camera: {{position: [0, 4, 6], target: [0, 0, 0], fov: 45}}
lights: [{light}]
objects:
  - {{mesh: sphere, detail: 64, translate: [0, {height}, 0], material: {white}}}
  - {{mesh: plane, detail: 32, scale: {floor}, material: {white}}}
shading: {{model: {model}, space: {space}, precision: {precision}}}
render: {{size: [{size}, {size}], background: [0, 0, 0, 0]}}
"""


def scene_text(light="directional", shadow="true", space="world", precision="fragment", size=512, **kw):
    values = {"height": 1.2, "floor": 4, "model": "lambert", **kw}
    line = LIGHTS[light].format(shadow=shadow) if light in LIGHTS else light
    return SCENE.format(light=line, space=space, precision=precision, size=size, white=WHITE, **values)


@dataclass
class Measured:
    iou: float
    acne: float  # fraction of exactly lit floor pixels too dark
    shadowed: int  # pixels of the exact shadow
    image: np.ndarray
    ref: object
    gl_shadow: np.ndarray
    ref_shadow: np.ndarray


def _srgb8(img: np.ndarray) -> np.ndarray:
    rgb = np.concatenate([img[..., :3], np.ones_like(img[..., :1])], -1)
    return to_8bit(rgb, "srgb")[..., :3].astype(np.int32)


def measure(session, text: str) -> Measured:
    scene = resolve(scene_from_text(text))
    img = session.render(scene)
    ref = reference_image(scene)
    unshadowed = _unshadowed(text)
    floor = (ref.object_index == 1) & (unshadowed[..., 0] > 0.02)
    ref_shadow = floor & (ref.rgba[..., 0] < 0.5 * unshadowed[..., 0])
    gl_shadow = floor & (img[..., 0] < 0.5 * unshadowed[..., 0])
    iou = (ref_shadow & gl_shadow).sum() / max((ref_shadow | gl_shadow).sum(), 1)
    lit = floor & (ref.rgba[..., 0] == unshadowed[..., 0])
    dark = lit & ((_srgb8(img) < _srgb8(ref.rgba) - 2).any(axis=-1))
    return Measured(
        float(iou), float(dark.sum() / lit.sum()), int(ref_shadow.sum()), img, ref, gl_shadow, ref_shadow
    )


def _unshadowed(text: str) -> np.ndarray:
    """The reference with no light casting: what each pixel would be lit."""
    import re

    plain = re.sub(r"shadow: (true|\{[^}]*\})", "shadow: false", text)
    return reference_image(resolve(scene_from_text(plain))).rgba
