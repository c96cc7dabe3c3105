"""Where shadow maps fail, measured against the exact reference's shadow rays (bench/shadows.py
charts these; tests/stability/test_shadow_*.py assert them, one failure mode a file).

The scene is a sphere over a floor, Lambert with no ambient, so a shadowed floor pixel is 0 and a
lit one its full value: the shadowed region is where the floor is darker than half its unshadowed
reference value (that splits a filtered edge in its middle), for the render and for the reference.
  iou         the two regions' intersection over union
  acne        exactly lit floor pixels (the reference's shadowed value equals its unshadowed one)
              more than two 8-bit sRGB steps too dark, as a fraction of them
  edge_px     the regions' symmetric difference over the exact boundary's length: the mean
              distance, in pixels, the edge is off
  detach_px   where a caster touches the floor, the distance from the contact point to the nearest
              shadowed pixel of the render (peter-panning), less the reference's own
"""

from __future__ import annotations

import re
from dataclasses import dataclass

import numpy as np

from lighthouse.benchmark.measure import interleaved_ms
from lighthouse.exact.scene import reference_image
from lighthouse.metrics import erode_mask
from lighthouse.output.encode import to_8bit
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


def scene_text(
    light="directional", shadow="true", space="world", precision="fragment", size=512, **kw
) -> str:
    """The sphere (radius 1, at ``height``) over the floor (half-width ``floor``), lit by one light:
    a name of LIGHTS or a light's YAML mapping; ``shadow``: the light's shadow value in YAML."""
    values = {"height": 1.2, "floor": 4, "model": "lambert", **kw}
    line = LIGHTS[light].format(shadow=shadow) if light in LIGHTS else light
    return SCENE.format(light=line, space=space, precision=precision, size=size, white=WHITE, **values)


@dataclass
class Measured:
    iou: float
    acne: float
    edge_px: float
    shadowed: int  # pixels of the exact shadow
    image: np.ndarray
    ref: object
    gl_shadow: np.ndarray
    ref_shadow: np.ndarray
    scene: object


def _srgb8(img: np.ndarray) -> np.ndarray:
    rgb = np.concatenate([img[..., :3], np.ones_like(img[..., :1])], -1)
    return to_8bit(rgb, "srgb")[..., :3].astype(np.int32)


def unshadowed_text(text: str) -> str:
    return re.sub(r"shadow: (true|\{[^}]*\})", "shadow: false", text)


def measure(session, text: str, floor_index: int = 1) -> Measured:
    scene = resolve(scene_from_text(text))
    img = session.render(scene)
    ref = reference_image(scene)
    unshadowed = reference_image(resolve(scene_from_text(unshadowed_text(text)))).rgba
    floor = (ref.object_index == floor_index) & (unshadowed[..., 0] > 0.02)
    ref_shadow = floor & (ref.rgba[..., 0] < 0.5 * unshadowed[..., 0])
    gl_shadow = floor & (img[..., 0] < 0.5 * unshadowed[..., 0])
    iou = (ref_shadow & gl_shadow).sum() / max((ref_shadow | gl_shadow).sum(), 1)
    lit = floor & (ref.rgba[..., 0] == unshadowed[..., 0])
    dark = lit & ((_srgb8(img) < _srgb8(ref.rgba) - 2).any(axis=-1))
    boundary = ref_shadow & ~erode_mask(ref_shadow)
    edge = (ref_shadow ^ gl_shadow).sum() / max(int(boundary.sum()), 1)
    return Measured(
        float(iou),
        float(dark.sum() / max(lit.sum(), 1)),
        float(edge),
        int(ref_shadow.sum()),
        img,
        ref,
        gl_shadow,
        ref_shadow,
        scene,
    )


def contact_pixel(scene, point) -> np.ndarray:
    """(row, col) of a world point in the image."""
    w, h = scene.render.size
    clip = scene.view.projection_matrix(w / h) @ scene.view.view_matrix() @ np.array([*point, 1.0])
    ndc = clip[:2] / clip[3]
    return np.array([(1 - ndc[1]) / 2 * h, (ndc[0] + 1) / 2 * w])


def detachment(m: Measured, point=(0.0, 0.0, 0.0)) -> float:
    """Pixels from the contact point to the render's nearest shadowed pixel, less the reference's."""

    def nearest(region: np.ndarray) -> float:
        rows, cols = np.nonzero(region)
        if len(rows) == 0:
            return float("inf")
        p = contact_pixel(m.scene, point)
        return float(np.sqrt((rows + 0.5 - p[0]) ** 2 + (cols + 0.5 - p[1]) ** 2).min())

    return max(nearest(m.gl_shadow) - nearest(m.ref_shadow), 0.0)


def shadow_setting(**keys) -> str:
    return "{" + ", ".join(f"{k}: {v}" for k, v in keys.items()) + "}"


def timed(session, texts: dict[str, str], rounds: int = 5) -> dict[str, float]:
    """Median synced draw time (ms) of each scene, interleaved round by round (compiled first)."""
    return interleaved_ms(session, {k: resolve(scene_from_text(t)) for k, t in texts.items()}, rounds)


# Peter-panning: a wall (a plane stood up, two-sided) on the floor, its shadow cast toward the
# camera by a low light, so the contact line shows: a depth bias lifts the shadow off it.
WALL = """
camera: {{position: [0, 3, 5], target: [0, 0.5, 0], fov: 45}}
lights: [{{type: directional, direction: [0.15, -{drop}, 1], shadow: {shadow}}}]
objects:
  - {{mesh: plane, detail: 8, rotate: [90, 0, 0], translate: [0, 1, -1], material: {white}}}
  - {{mesh: plane, detail: 32, scale: 3, material: {white}}}
shading: {{model: lambert}}
render: {{size: [{size}, {size}], background: [0, 0, 0, 0]}}
"""


def wall_text(shadow: str = "true", size: int = 384, drop: float = 0.6) -> str:
    return WALL.format(shadow=shadow, size=size, drop=drop, white=WHITE)


def contact_gap(m: Measured, x_range=(-0.8, 0.8), z: float = -1.0) -> float:
    """Peter-panning: the median over the wall's base of the distance, in pixels along the image's
    columns, from the contact line to where the render's shadow begins, less the reference's."""
    gaps = []
    for x in np.linspace(*x_range, 9):
        base = contact_pixel(m.scene, (x, 0.0, z))
        col = int(base[1])
        row0 = int(np.ceil(base[0]))
        column_gl = np.nonzero(m.gl_shadow[row0:, col])[0]
        column_ref = np.nonzero(m.ref_shadow[row0:, col])[0]
        if len(column_ref) == 0:
            continue
        gl = column_gl[0] if len(column_gl) else m.gl_shadow.shape[0]
        gaps.append(float(gl - column_ref[0]))
    return float(np.median(gaps)) if gaps else float("nan")
