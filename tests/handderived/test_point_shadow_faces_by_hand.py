"""Each of the six faces of a point light's shadow cube (lighthouse/frame/shadow_fit.py CUBE_FACES,
frame/shadows.py, glsl/lib/shadows.glsl shadow_cube): the light at the centre of a box of six
walls 2 away, a small sphere 1 out along each axis and off it to one side, and each wall's shadow
worked out here: a wall point P is in shadow where the segment from the light to P passes through
a sphere (centre c, radius r), i.e. where |c - (c . u) u| < r with u = P / |P| and 0 < c . u < |P|.

Each caster sits 0.35 and 0.15 off its axis along the face's two other axes, so its shadow is off
the face's centre on both: a face looked up with another face's view, or with its own view turned,
mirrored or with its axes swapped, puts the shadow somewhere else (0.7 and 0.3 from the centre,
0.45 across: mirrored or turned, it overlaps its true place by less than half). Four smaller
spheres per face cast shadows near the wall's corners, 35 to 43 degrees off the axis, next to the
edges where one face hands over to the next: a face whose view does not point along its axis
(tilted 11 degrees, its map no longer reaches one of its edges) loses one of those.

(A face's up vector turned or flipped changes nothing here, rightly: the map is drawn and read
through the same matrix.)
"""

from __future__ import annotations

import numpy as np
import pytest

from lighthouse.scene import resolve, scene_from_text

# axis, then the two directions the caster is moved along (also the camera's right and up)
FACES = {
    "+X": ((1, 0, 0), (0, 0, 1), (0, 1, 0)),
    "-X": ((-1, 0, 0), (0, 0, -1), (0, 1, 0)),
    "+Y": ((0, 1, 0), (-1, 0, 0), (0, 0, -1)),
    "-Y": ((0, -1, 0), (-1, 0, 0), (0, 0, 1)),
    "+Z": ((0, 0, 1), (-1, 0, 0), (0, 1, 0)),
    "-Z": ((0, 0, -1), (1, 0, 0), (0, 1, 0)),
}
RADIUS, WALL, SIZE = 0.2, 2.0, 64
# rotate: the plane's +Y normal turned to face the light from the wall on each axis
WALL_ROTATE = {
    "+X": (0, 0, 90),
    "-X": (0, 0, -90),
    "+Y": (180, 0, 0),
    "-Y": (0, 0, 0),
    "+Z": (-90, 0, 0),
    "-Z": (90, 0, 0),
}
WHITE = "{color: [1, 1, 1], ka: 0, kd: 1, ks: 0}"


CORNER_RADIUS = 0.1
CORNERS = [(su * 0.8, sv * 0.7) for su in (1, -1) for sv in (1, -1)]


def caster(face: str, offset=(0.35, 0.15)) -> np.ndarray:
    axis, right, up = (np.array(v, np.float64) for v in FACES[face])
    return axis + offset[0] * right + offset[1] * up


def spheres() -> list[tuple[np.ndarray, float]]:
    """(centre, radius) of every caster: each face's main one, then its four near the corners."""
    main = [(caster(f), RADIUS) for f in FACES]
    return main + [(caster(f, o), CORNER_RADIUS) for f in FACES for o in CORNERS]


def scene_text(face: str) -> str:
    """The whole box and all six casters, seen from 1.5 out along ``face``'s axis, looking at its
    wall (orthographic, 4 high: the wall fills the frame); the other casters are behind the eye."""
    axis, _, up = FACES[face]
    objects = [
        f"{{mesh: sphere, detail: {48 if r == RADIUS else 24}, scale: {r}, translate: {c.tolist()}, material: {WHITE}}}"
        for c, r in spheres()
    ]
    objects += [
        f"{{mesh: plane, detail: 1, scale: {WALL}, translate: {(WALL * np.array(FACES[f][0])).tolist()}, "
        f"rotate: {list(WALL_ROTATE[f])}, material: {WHITE}}}"
        for f in FACES
    ]
    eye, target = 1.5 * np.array(axis), WALL * np.array(axis)
    return (
        f"camera: {{position: {eye.tolist()}, target: {target.tolist()}, up: {list(up)}, "
        "projection: orthographic, height: 4}\n"
        "lights: [{type: point, position: [0, 0, 0], shadow: true}]\n"
        "objects:\n" + "".join(f"  - {o}\n" for o in objects) + "shading: {model: lambert}\n"
        f"render: {{size: [{SIZE}, {SIZE}], background: [0, 0, 0, 0]}}\n"
    )


def wall_points(face: str) -> np.ndarray:
    """(SIZE, SIZE, 3): the wall's point under each pixel centre. gluLookAt: right = forward x up,
    which is the face's listed ``right`` (forward = axis), so column i is at u = ((i + 0.5) / 64 x 2
    - 1) x 2 along it and row j at v = (1 - (j + 0.5) / 64 x 2) x 2 along up."""
    axis, right, up = (np.array(v, np.float64) for v in FACES[face])
    assert np.allclose(np.cross(axis, up), right)
    s = ((np.arange(SIZE) + 0.5) / SIZE * 2 - 1) * 2
    U, V = np.meshgrid(s, -s)
    return WALL * axis + U[..., None] * right + V[..., None] * up


def in_shadow(P: np.ndarray, c: np.ndarray, r: float) -> np.ndarray:
    """Where the segment from the light (the origin) to P passes through the sphere (c, r)."""
    dist = np.linalg.norm(P, axis=-1)
    u = P / dist[..., None]
    along = u @ c
    off = np.linalg.norm(c - along[..., None] * u, axis=-1)
    return (off < r) & (along > 0) & (along < dist)


def boundary(mask: np.ndarray) -> np.ndarray:
    """Pixels within one pixel (8-neighbourhood) of a change of ``mask``."""
    m = np.pad(mask, 1, mode="edge")
    near = np.zeros_like(mask)
    for dy in (-1, 0, 1):
        for dx in (-1, 0, 1):
            near |= m[1 + dy : 1 + dy + SIZE, 1 + dx : 1 + dx + SIZE] != mask
    return near


@pytest.mark.parametrize("face", FACES)
def test_each_cube_face_casts_its_shadow_where_the_rays_say(session, face):
    img = session.render(resolve(scene_from_text(scene_text(face))))
    assert np.all(img[..., 3] == 1.0)
    red = img[..., 0].astype(np.float64)
    P = wall_points(face)
    each = [in_shadow(P, c, r) for c, r in spheres()]
    expected_shadow = np.logical_or.reduce(each)
    # What the scene is built to show: the main caster's shadow about 0.45 across (143 pixels), off
    # the wall's centre on both axes; four near its corners (48 pixels each), each whole within
    # the wall; no shadow of another face's casters.
    main = each[list(FACES).index(face)]
    assert main.sum() == 143
    rows, cols = np.nonzero(main)
    assert cols.mean() > SIZE / 2 + 8 and rows.mean() < SIZE / 2 - 2  # right of and above the centre
    corners = [each[len(FACES) + 4 * list(FACES).index(face) + k] for k in range(4)]
    for m in corners:
        assert m.sum() == 48 and not (m[0].any() or m[-1].any() or m[:, 0].any() or m[:, -1].any())
    assert np.array_equal(expected_shadow, main | np.logical_or.reduce(corners))
    # Lambert, no ambient: lit pixels are 1 x N.L / 1 (no attenuation) with N.L = 2 / |P|.
    lit_value = WALL / np.linalg.norm(P, axis=-1)
    inner = ~boundary(expected_shadow)
    shadowed = red < 0.5 * lit_value
    # Away from the shadow's edge (a pixel each side, where the map's texels and its filter decide)
    # every pixel is on the side the rays put it: measured, no pixel off (one on the edge, each face).
    assert np.array_equal(shadowed[inner], expected_shadow[inner])
    # Measured on llvmpipe: shadowed pixels inside exactly 0, lit ones within 7.6e-8 of N.L
    # (tolerance 3x): the map darkens nothing it should not (no acne on the walls).
    assert np.all(red[inner & expected_shadow] == 0.0)
    lit = inner & ~expected_shadow
    np.testing.assert_allclose(red[lit], lit_value[lit], rtol=0, atol=2.3e-7)
