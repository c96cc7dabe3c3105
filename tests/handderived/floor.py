"""A floor seen from straight above through an orthographic camera: every pixel's world point is
known by hand, so a lighting formula can be evaluated for it in a few lines of NumPy."""

from __future__ import annotations

import numpy as np

from lighthouse.scene import resolve, scene_from_text

SIZE = (64, 48)  # width != height, so that an aspect mistake moves pixels
HEIGHT = 4.0  # orthographic view height, world units
EYE = np.array([0.0, 4.0, 0.0])

SCENE = """
camera: {{position: [0, 4, 0], target: [0, 0, 0], up: [0, 0, -1], projection: orthographic, height: 4}}
lights: [{lights}]
objects: [{{mesh: plane, detail: 1, scale: 4, material: {material}}}]
shading: {{model: {model}{shading}}}
render: {{size: [64, 48], background: [0, 0, 0, 0]}}
"""


def world_points() -> np.ndarray:
    """(H, W, 3) floor points under the pixel centres. Looking down -Y with up = -Z, the image's
    right is +X and its top is -Z (gluLookAt: right = forward x up)."""
    w, h = SIZE
    x = ((np.arange(w) + 0.5) / w * 2 - 1) * HEIGHT / 2 * (w / h)
    y = (1 - (np.arange(h) + 0.5) / h * 2) * HEIGHT / 2
    X, Y = np.meshgrid(x, y)
    return np.stack([X, np.zeros_like(X), -Y], axis=-1)


def render_floor(session, lights: str, material: str, model: str, shading: str = "") -> np.ndarray:
    text = SCENE.format(lights=lights, material=material, model=model, shading=shading)
    img = session.render(resolve(scene_from_text(text)))
    assert img.shape == (SIZE[1], SIZE[0], 4) and np.all(img[..., 3] == 1.0)  # the floor fills it
    return img[..., :3].astype(np.float64)


def unit(v) -> np.ndarray:
    v = np.asarray(v, dtype=np.float64)
    return v / np.linalg.norm(v, axis=-1, keepdims=True)


def point_light(position, P) -> tuple[np.ndarray, np.ndarray]:
    """(L, d): the unit vector to the light and its distance, per point."""
    to = np.asarray(position, dtype=np.float64) - P
    d = np.linalg.norm(to, axis=-1, keepdims=True)
    return to / d, d
