"""Screen space's per-tile light lists (lighthouse/frame/light_tiles.py): a light's rectangle by
hand, the lists conservative (every light that reaches a surface point is listed for its pixel's
tile), short (the cost follows the lights that reach a pixel), and the lights with no range listed
once for every pixel."""

from __future__ import annotations

import math

import numpy as np

from lighthouse import maths
from lighthouse.frame.light_tiles import TILE_SIZE, light_rects, tile_lists
from lighthouse.shaders.features import LIGHT_TEXTURE_WIDTH


def perspective(fov_deg: float, aspect: float, near: float = 0.1, far: float = 100.0) -> np.ndarray:
    """The OpenGL perspective matrix, written out (not lighthouse's)."""
    f = 1.0 / math.tan(math.radians(fov_deg) / 2)
    return np.array(
        [
            [f / aspect, 0, 0, 0],
            [0, f, 0, 0],
            [0, 0, (far + near) / (near - far), 2 * far * near / (near - far)],
            [0, 0, -1, 0],
        ]
    )


def decode(texels: np.ndarray, tiles_x: int, tiles_y: int):
    """(the lights with no range, {tile: its listed lights}) read back as lib/light_tiles.glsl does."""
    g = int(texels[0])
    unbounded = texels[1 : 1 + g].tolist()
    lists = {}
    for t in range(tiles_x * tiles_y):
        first, count = int(texels[1 + g + 2 * t]), int(texels[2 + g + 2 * t])
        lists[t] = texels[first : first + count].tolist()
    return unbounded, lists


def test_a_light_straight_ahead_by_hand():
    """fov 90, 100x100: the box of a light of range 1 at (0, 0, -5) spans x in [-1, 1] at z = -4,
    its nearest face, where x/(-z) = 1/4 maps to pixel (0.25 * 0.5 + 0.5) * 100 = 62.5 (and 37.5):
    widened by a pixel for rounding, [36, 64) both ways."""
    rect = light_rects(np.array([[0.0, 0.0, -5.0]]), np.array([1.0]), perspective(90, 1.0), (100, 100))
    assert rect.tolist() == [[36, 36, 64, 64]]


def test_lights_behind_across_and_beside_the_frame():
    proj = perspective(60, 1.0)
    rects = light_rects(
        np.array([[0.0, 0.0, 0.5], [0.0, 0.0, -0.3], [100.0, 0.0, -5.0]]),
        np.array([1.0, 1.0, 1.0]),
        proj,
        (64, 64),
    )
    assert rects[0].tolist() == [0, 0, 64, 64]  # its box reaches behind the eye: the whole frame
    assert rects[1].tolist() == [0, 0, 64, 64]  # the eye inside its range
    x0, _, x1, _ = rects[2]
    assert x0 >= x1  # far to the right: no pixel


def test_the_lists_are_conservative():
    """Random lights in view, random surface points within each one's range: the light is listed
    for the tile of the pixel the point lands on (or is unbounded)."""
    rng = np.random.default_rng(5)
    size, proj = (200, 150), perspective(50, 200 / 150)
    n = 300
    pos = np.c_[rng.uniform(-3, 3, n), rng.uniform(-2, 2, n), rng.uniform(-12, -2, n)]
    ranges = rng.uniform(0.05, 1.5, n)
    ranges[::37] = np.inf
    texels, tiles_x = tile_lists(pos, ranges, proj, size)
    tiles_y = -(-size[1] // TILE_SIZE)
    unbounded, lists = decode(texels, tiles_x, tiles_y)
    assert unbounded == np.flatnonzero(~np.isfinite(ranges)).tolist()
    checked = 0
    for i in np.flatnonzero(np.isfinite(ranges)):
        d = rng.normal(size=(40, 3))
        d *= (ranges[i] * rng.uniform(0, 0.999, 40) / np.linalg.norm(d, axis=1))[:, None]
        for p in pos[i] + d:
            clip = proj @ np.r_[p, 1.0]
            if clip[3] <= 0:
                continue
            px = (clip[:2] / clip[3] * 0.5 + 0.5) * size
            if not (0 <= px[0] < size[0] and 0 <= px[1] < size[1]):
                continue
            tile = int(px[1]) // TILE_SIZE * tiles_x + int(px[0]) // TILE_SIZE
            assert i in lists[tile], (i, p, px)
            checked += 1
    assert checked > 3000


def test_the_lists_follow_the_lights_that_reach_a_tile():
    """The bench's aim scene (1024 lights of range 0.6 over a 10 x 10 floor, seen from above and
    behind): a point of the floor is within reach of about 18 of them (16 lights a unit of area
    over the spiral's disc of radius 4.5, each reaching pi 0.6^2 around it), and a tile lists the
    lights whose box it meets, looser than that (measured: 45 on average, at most 102), not 1024."""
    from lighthouse.benchmark.extras import light_scene
    from lighthouse.frame.light_tiles import listed_lights
    from lighthouse.scene import resolve, scene_from_text

    scene = resolve(scene_from_text(light_scene(1024)))
    view, proj = scene.view.view_matrix(), scene.view.projection_matrix(1.0)
    listed, ranges = listed_lights(scene.lights)
    eye = np.array([maths.transform_point(view, li.position) for li in listed])
    texels, tiles_x = tile_lists(eye, ranges, proj, (512, 512))
    _, lists = decode(texels, tiles_x, tiles_x)
    counts = np.array([len(v) for v in lists.values()])
    assert counts.max() < 128 and counts.mean() < 64, (counts.mean(), counts.max())
    assert counts.sum() > 1024  # every light is somewhere (all are in view)
    assert len(texels) % LIGHT_TEXTURE_WIDTH == 0
