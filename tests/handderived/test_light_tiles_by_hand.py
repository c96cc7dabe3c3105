"""Screen space's light tiles (frame/light_tiles.py, glsl/lib/light_tiles.glsl) on a floor lit by
ranged point and spot lights given in mixed order, every pixel's lighting worked out here from
docs/conventions.md: the attenuation, the range window clamp(1 - (d/r)^4, 0, 1)^2 and the spot's
smoothstep cone, summed over the lights.

The tiles list a light by its index among the point lights followed by the spot lights, and the
loop reads an index below NUM_POINT_LIGHTS as a point light: a list built in another order (the
scene's, or spot lights first), a light's entries filed under another tile, or a list read from
the wrong place lights pixels with another light's position, colour and range. Each light here
has its own colour and place, so that any of those moves colour to where the formula puts none.
The same frame in eye space (no tiles: every light for every pixel) must agree with it.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from lighthouse.scene import resolve, scene_from_text
from tests.handderived.floor import render_floor, unit, world_points

N = np.array([0.0, 1.0, 0.0])
ALBEDO = np.array([0.8, 0.6, 1.0])
WHITE = "{color: [0.8, 0.6, 1.0], ka: 0, kd: 1, ks: 0}"


def point(position, color, intensity, attenuation, range_) -> dict:
    keys = dict(position=position, color=color, intensity=intensity, attenuation=attenuation)
    return {"type": "point", **keys, "range": range_}


def spot(position, direction, inner, outer, color, intensity, attenuation, range_) -> dict:
    cone = dict(type="spot", direction=direction, inner=inner, outer=outer)
    return {**point(position, color, intensity, attenuation, range_), **cone}


# Scene order interleaves the types, so the lists' numbering (points, then spots) differs from it.
# spot(position, direction, inner, outer, colour, intensity, attenuation, range); point(position,
# colour, intensity, attenuation, range); range None: no range, in the list every pixel reads first.
LIGHTS = [
    spot([-1.6, 0.5, -1.1], [0, -1, 0], 20, 50, [1, 0.1, 0.1], 1.5, [1, 0, 0], 1.1),
    point([1.5, 0.35, 0.9], [0.1, 1, 0.1], 1.2, [1, 0.5, 0], 0.9),
    spot([0.1, 0.7, 0.8], [0.4, -1, -0.3], 10, 35, [0.1, 0.2, 1], 2.0, [1, 0, 1], 1.4),
    point([-0.9, 0.3, 1.2], [1, 1, 0.1], 1.0, [1, 0, 0], 0.7),
    point([0.0, 3.0, 0.0], [0.1, 0.1, 0.1], 1.0, [1, 0, 0], None),
    spot([1.0, 0.6, -0.5], [-0.2, -1, 0], 15, 40, [1, 0.2, 1], 1.8, [1, 0, 0], 1.2),
    point([0.6, 0.25, -0.6], [0.1, 1, 1], 0.8, [1, 0, 0], 0.6),
    spot([-0.3, 2.5, -0.2], [0, -1, 0], 10, 20, [0.3, 0.3, 0.05], 1.0, [1, 0, 0], None),
]


def yaml_light(li: dict) -> str:
    keys = ["type", "position", "color", "intensity", "attenuation"]
    keys += ["direction", "inner", "outer"] if li["type"] == "spot" else []
    keys += ["range"] if li["range"] is not None else []
    return "{" + ", ".join(f"{k}: {li[k]}" for k in keys) + "}"


def smoothstep(e0, e1, x):
    t = np.clip((x - e0) / max(e1 - e0, 1e-6), 0.0, 1.0)
    return t * t * (3 - 2 * t)


def lit_floor(P: np.ndarray, lights=LIGHTS) -> tuple[np.ndarray, np.ndarray]:
    """(lambert colour, (n_lights, ...) each light's own share of red+green+blue) at floor points P."""
    total = np.zeros(P.shape)
    shares = []
    for li in lights:
        to = np.asarray(li["position"], np.float64) - P
        d = np.linalg.norm(to, axis=-1)
        L = to / d[..., None]
        c, lin, q = li["attenuation"]
        f = 1 / (c + lin * d + q * d**2)
        if li["range"] is not None:
            f = f * np.clip(1 - (d / li["range"]) ** 4, 0, 1) ** 2
        if li["type"] == "spot":
            co, ci = math.cos(math.radians(li["outer"])), math.cos(math.radians(li["inner"]))
            f = f * smoothstep(co, ci, -L @ unit(li["direction"]))
        term = li["intensity"] * np.asarray(li["color"]) * ALBEDO * (f * np.maximum(L @ N, 0))[..., None]
        total += term
        shares.append(term.sum(axis=-1))
    return total, np.array(shares)


# Screen space reads the albedo back from half floats and the normal from 16-bit octahedral texels
# (render.gbuffer: auto is oct16-depth): measured on llvmpipe, at most 6.9e-4 of the value from the
# formula (4.1e-4 absolute; exactly 0 where no light reaches), where eye space is within 3.4e-6
# (4.8e-6 in the perspective frame). Tolerances: 3x those. A light misfiled by the tiles is off by
# tenths (the audit's mutant: 198 steps).
SCREEN = dict(rtol=2e-3, atol=1e-5)
EYE = dict(rtol=0, atol=1e-5)
SUBSETS = {
    "mixed": LIGHTS,
    # Lists of one type compile the loop's other branches (NUM_SPOT_LIGHTS or NUM_POINT_LIGHTS 0).
    "points": [li for li in LIGHTS if li["type"] == "point"],
    "spots": [li for li in LIGHTS if li["type"] == "spot"],
}


@pytest.mark.parametrize("subset", SUBSETS)
def test_ranged_point_and_spot_lights_in_screen_space_by_hand(session, subset):
    """The floor from straight above (tests/handderived/floor.py: 64x48, four by three tiles of 16):
    screen space equals the formula and eye space at every pixel."""
    chosen = SUBSETS[subset]
    lights = ", ".join(yaml_light(li) for li in chosen)
    screen = render_floor(session, lights, WHITE, "lambert", ", space: screen")
    eye = render_floor(session, lights, WHITE, "lambert", ", space: eye")
    expected, shares = lit_floor(world_points(), chosen)
    # The scene is what it is meant to be: each ranged light alone lights a part of the floor (more
    # than a 64th of it), and some 16-pixel tile holds the light of two, so lists hold several.
    ranged = [k for k, li in enumerate(chosen) if li["range"] is not None]
    assert all((shares[k] > 0.02).mean() > 1 / 64 for k in ranged)
    per_tile = (shares[ranged] > 0).reshape(len(ranged), 3, 16, 4, 16).any(axis=(2, 4))
    assert per_tile.sum(axis=0).max() >= 2
    assert (shares[ranged].sum(axis=0) == 0).mean() > 0.1  # and a tenth of it no ranged light reaches
    np.testing.assert_allclose(screen, expected, **SCREEN)
    np.testing.assert_allclose(eye, expected, **EYE)
    np.testing.assert_allclose(screen, eye, **SCREEN)


PERSPECTIVE = """
camera: {{position: [0.3, 4, 3.2], target: [0, 0, 0], up: [0, 1, 0], fov: 50}}
lights: [{lights}]
objects: [{{mesh: plane, detail: 1, scale: 30, material: {material}}}]
shading: {{model: lambert, space: {space}}}
render: {{size: [96, 72], background: [0, 0, 0, 0]}}
"""


def perspective_floor_points(eye, target, up, fov, size) -> np.ndarray:
    """(H, W, 3) floor (y = 0) points under the pixel centres: gluLookAt's basis written out, the
    pixel's ray from the eye, and where it meets y = 0."""
    eye, target, up = (np.asarray(v, np.float64) for v in (eye, target, up))
    forward = unit(target - eye)
    right = unit(np.cross(forward, up))
    true_up = np.cross(right, forward)
    w, h = size
    ty = math.tan(math.radians(fov) / 2)
    x = ((np.arange(w) + 0.5) / w * 2 - 1) * ty * w / h
    y = (1 - (np.arange(h) + 0.5) / h * 2) * ty
    X, Y = np.meshgrid(x, y)
    rays = forward + X[..., None] * right + Y[..., None] * true_up
    t = -eye[1] / rays[..., 1]
    assert np.all(t > 0)  # every pixel sees the floor (no horizon in the frame)
    return eye + t[..., None] * rays


def test_ranged_lights_in_a_perspective_screen_space_frame_by_hand(session):
    """Seen at an angle, through a perspective (the tiles' rectangles divide by w): 96x72 is six by
    five tiles, the near lights large on screen and the far ones small."""
    lights = ", ".join(yaml_light(li) for li in LIGHTS)
    images = {}
    for space in ("screen", "eye"):
        text = PERSPECTIVE.format(lights=lights, material=WHITE, space=space)
        img = session.render(resolve(scene_from_text(text)))
        assert np.all(img[..., 3] == 1.0)  # the floor fills the frame
        images[space] = img[..., :3].astype(np.float64)
    P = perspective_floor_points([0.3, 4, 3.2], [0, 0, 0], [0, 1, 0], 50, (96, 72))
    expected, shares = lit_floor(P)
    for share, li in zip(shares, LIGHTS, strict=True):
        assert (share > 0.02).mean() > 1 / 200, li  # each light is in the frame
    np.testing.assert_allclose(images["screen"], expected, **SCREEN)
    np.testing.assert_allclose(images["eye"], expected, rtol=0, atol=1.5e-5)
    np.testing.assert_allclose(images["screen"], images["eye"], **SCREEN)
