"""The outline showcase's artifacts (issue #9), each measured against geometry computed here or
against scikit-image: wireframe lines where the teapot hides its bottom pole, and across the hole
of an open tube; a post-process outline's frame drawn with no occlusion (the Sobel spout, doubled
and broken Canny lines); Canny's suppression breaking lines where they meet. A guard besides: a
disk's Canny ring is thin and whole."""

from __future__ import annotations

from pathlib import Path

import numpy as np
from scipy import ndimage
from skimage.feature import canny

from lighthouse.scene import resolve, scene_from_text
from tests.helpers import save_failure
from tests.render.test_outlines import classes
from tests.render.test_post_outlines import render as render_post

SCENES = Path(__file__).resolve().parents[2] / "scenes"
RED = "[1, 0, 0]"  # the outline colour classes() finds


def to_pixels(scene, world: np.ndarray) -> np.ndarray:
    """World points (n, 3) to image coordinates (n, 2): x right, y down, pixel centres at +0.5."""
    w, h = scene.render.size
    clip = (
        np.c_[world, np.ones(len(world))] @ (scene.view.projection_matrix(w / h) @ scene.view.view_matrix()).T
    )
    ndc = clip[:, :2] / clip[:, 3:]
    return np.c_[(ndc[:, 0] + 1) / 2 * w, (1 - ndc[:, 1]) / 2 * h]


def in_world(node, points: np.ndarray) -> np.ndarray:
    return points @ node.matrix[:3, :3].T + node.matrix[:3, 3]


# -- wireframe ---------------------------------------------------------------------------------


def test_wireframe_draws_nothing_where_the_teapot_hides_its_bottom_pole(session):
    """The lathed pole is a ring of vertices 1e-4 from the axis (scripts/make_assets.py), so a fan
    of slivers, with no area once snapped to the screen, 1.5 units behind the body's front wall.
    Polygon offset on them passed every depth test on llvmpipe (even a positive offset) and drew a
    star of 132 pixels; no line may show within 25 pixels of the pole's projection, away from the
    body's own outer silhouette."""
    overrides = [f"outline.color={RED}", "render.samples=1"]
    scene = session.load(SCENES / "outline_wireframe.yaml", overrides)
    _, outline, _ = classes(session.render(scene))
    session.render(session.load(SCENES / "outline_wireframe.yaml", ["outline=null", "render.samples=1"]))
    inside = ndimage.binary_erosion(session.frame.coverage > 0.5, iterations=5)
    ((px, py),) = to_pixels(scene, in_world(scene.nodes[0], np.array([[0.0, -0.7, 0.0]])))
    yy, xx = np.mgrid[0 : outline.shape[0], 0 : outline.shape[1]] + 0.5
    near_pole = (np.hypot(xx - px, yy - py) < 25) & inside
    assert near_pole.sum() > 500  # the pole projects well inside the body
    assert outline[near_pole].sum() == 0, outline[near_pole].sum()
    assert outline.sum() > 1500  # the silhouettes are still drawn


TUBE = """
camera: {{position: [0, {y}, {z}], target: [0, 0, 0], projection: orthographic, height: 6}}
lights: [{{type: directional, direction: [0, -1, -0.5]}}]
objects: [{{mesh: {mesh}, material: {{color: [0, 1, 0], ka: 0.2}}, outline: {{method: wireframe, width: 2, color: {red}}}}}]
shading: {{model: lambert}}
render: {{size: [240, 240], background: [0, 0, 1, 1], samples: 1}}
"""


def open_tube(path: Path, segments: int = 48, rings: int = 9) -> Path:
    """A tube of radius 1 from y = -2 to 2 with no caps, counter-clockwise seen from outside."""
    phi = np.linspace(0, 2 * np.pi, segments, endpoint=False)
    y = np.linspace(-2, 2, rings)
    v = np.stack(np.broadcast_arrays(np.sin(phi), y[:, None], np.cos(phi)), -1).reshape(-1, 3)
    lines = [f"v {a:.6f} {b:.6f} {c:.6f}" for a, b, c in v]
    for i in range(rings - 1):
        for j in range(segments):
            a, b = i * segments + j, i * segments + (j + 1) % segments
            c, d = a + segments, b + segments
            lines += [f"f {a + 1} {b + 1} {c + 1}", f"f {b + 1} {d + 1} {c + 1}"]
    path.write_text("\n".join(lines) + "\n")
    return path


def test_wireframe_draws_no_lines_of_back_faces_seen_through_a_hole(session, tmp_path):
    """Looking 60 degrees down into an open tube, the inside of its far wall (back faces) fills
    the top rim's ellipse. Drawing every back face's lines drew that wall's whole grid there; only
    the rim (an open edge) and the two side silhouettes are outlines."""
    up = np.radians(60)
    mesh = open_tube(tmp_path / "tube.obj")
    text = TUBE.format(y=5 * np.sin(up), z=5 * np.cos(up), mesh=mesh, red=RED)
    scene = resolve(scene_from_text(text, str(tmp_path / "s.yaml")))
    img = session.render(scene)
    _, outline, _ = classes(img)
    phi = np.linspace(0, 2 * np.pi, 720, endpoint=False)
    rim = to_pixels(scene, np.c_[np.sin(phi), np.full_like(phi, 2.0), np.cos(phi)])
    ((cx, cy),) = to_pixels(scene, np.array([[0.0, 2.0, 0.0]]))
    a, b = np.abs(rim[:, 0] - cx).max(), np.abs(rim[:, 1] - cy).max()  # the ellipse's half-axes
    yy, xx = np.mgrid[0:240, 0:240] + 0.5
    hole = ((xx - cx) / (a - 4)) ** 2 + ((yy - cy) / (b - 4)) ** 2 < 1  # 4 px inside the rim
    assert hole.sum() > 3000
    if outline[hole].sum() != 0:
        expected = np.where(hole[..., None], [0.0, 0.6, 0.0, 1.0], img)  # the wall, no line on it
        save_failure("wireframe_through_a_hole", img, expected)
    assert outline[hole].sum() == 0, outline[hole].sum()
    # The rim itself is drawn all round: every point of the exact ellipse has a line pixel by it.
    near_line = ndimage.distance_transform_edt(~outline) <= 1.5
    on_rim = near_line[rim[:, 1].astype(int), rim[:, 0].astype(int)]
    assert on_rim.mean() > 0.97, on_rim.mean()


# -- post-process outlines: the frame under them -------------------------------------------------

SPHERES = """
camera: {position: [0, 0, 6], target: [0, 0, 0], fov: 40}
lights: [{type: directional, direction: [0, 0, -1]}]
objects:
  - {mesh: sphere, detail: 48, translate: [0, 0, 1], material: {color: [1, 0, 0], ka: 0.2}}
  - {mesh: sphere, detail: 48, translate: [0.5, 0, -1], material: {color: [0, 1, 0], ka: 0.2}}
render: {size: [200, 200], samples: 1}
"""
NO_EDGES = "{method: sobel, depth_threshold: 1e9, normal_threshold: 1e9}"


def test_a_post_process_outline_keeps_the_depth_test(session):
    """The near sphere is drawn first. The frame under a post-process outline lost its depth test
    (moderngl's clear of the geometry buffer's own framebuffer, which has no depth, left depth
    writes off), so the far sphere was painted over the near one. Its geometry buffer must hold the
    nearest surface: eye depth as the exact ray-sphere intersection computes it."""
    scene = resolve(scene_from_text(SPHERES + f"outline: {NO_EDGES}\n"))
    _, kept = render_post(session, NO_EDGES, {"gbuffer"}, SPHERES)
    depth = kept["gbuffer"][..., 3].astype(np.float64)
    w, h = scene.render.size
    inverse = np.linalg.inv(scene.view.projection_matrix(w / h) @ scene.view.view_matrix())
    yy, xx = np.mgrid[0:h, 0:w] + 0.5
    far = np.stack([xx / w * 2 - 1, 1 - yy / h * 2, np.ones_like(xx), np.ones_like(xx)], -1) @ inverse.T
    eye = np.asarray(scene.view.position, np.float64)
    ray = far[..., :3] / far[..., 3:] - eye
    ray /= np.linalg.norm(ray, axis=-1, keepdims=True)
    nearest = np.full((h, w), np.inf)
    for centre in ([0, 0, 1], [0.5, 0, -1]):
        oc = eye - centre
        half_b = (ray * oc).sum(-1)
        disc = half_b**2 - (oc**2).sum() + 1
        t = -half_b - np.sqrt(np.where(disc > 0, disc, np.nan))
        nearest = np.fmin(nearest, np.where(disc > 0, t, np.inf))
    # Eye depth is the distance along the view axis (-Z): the ray's length times its cosine.
    axis = scene.view.target - eye
    expected = nearest * (ray @ (axis / np.linalg.norm(axis)))
    both = ndimage.binary_erosion(np.isfinite(expected) & (depth < 50), iterations=2)
    error = np.abs(depth - expected)[both]
    assert both.sum() > 8000
    # Two tolerances: a 48-band sphere's facets lie within about 2e-3 of the exact sphere where the
    # ray meets it squarely, more at the rim where it grazes; the spheres are 2 units apart.
    assert error.max() < 0.05 and (error > 4e-3).mean() < 0.02, (error.max(), (error > 4e-3).mean())
    # And the image is the one the frame makes with no outline at all.
    plain = session.render(resolve(scene_from_text(SPHERES + "outline: null\n")))
    img, _ = render_post(session, NO_EDGES, set(), SPHERES)
    assert np.abs(img[..., :3] - plain[..., :3]).max() < 1e-5


def spout_profiles(scene, us: np.ndarray, samples: int = 41):
    """Points across the teapot's spout on screen, perpendicular to its axis, and their distance
    in pixels to the nearer side of the spout (the spout is swept by scripts/make_assets.py: centre
    (0.7 + u, -0.3 + 0.8 u^1.6, 0), radius 0.2 - 0.11 u)."""
    node = scene.nodes[0]

    def centre(u):
        return np.c_[0.7 + u, -0.3 + 0.8 * u**1.6, np.zeros_like(u)]

    world = in_world(node, centre(us))
    axis = in_world(node, centre(us + 1e-3)) - world
    c = to_pixels(scene, world)
    tangent = to_pixels(scene, world + axis) - c
    across = np.c_[-tangent[:, 1], tangent[:, 0]] / np.linalg.norm(tangent, axis=1, keepdims=True)
    # The half-width on screen: the tube's radius perpendicular to its axis and to the eye ray.
    side = np.cross(axis, scene.view.position - world)
    side /= np.linalg.norm(side, axis=1, keepdims=True)
    half = np.linalg.norm(to_pixels(scene, world + (0.2 - 0.11 * us)[:, None] * side) - c, axis=1)
    t = np.linspace(-1, 1, samples)[None, :] * (half[:, None] - 0.5)
    points = c[:, None, :] + t[..., None] * across[:, None, :]
    return points, half[:, None] - np.abs(t)


def test_sobel_outlines_the_spout_at_its_sides_only(session):
    """Across the spout, Sobel edges belong within a band of the outline's width and the operator's
    reach from its two sides; the spout was solid black with stair steps (the far wall's inside
    showing through the near wall, ring by ring, in the geometry buffer)."""
    overrides = [f"outline.color={RED}"]
    scene = session.load(SCENES / "outline_sobel.yaml", overrides)
    img = session.render(scene)
    _, outline, _ = classes(img)
    points, from_side = spout_profiles(scene, np.linspace(0.7, 0.92, 12))
    hit = outline[points[..., 1].astype(int), points[..., 0].astype(int)]
    band = scene.post_outline.width + 3  # the dilation, the 3x3 operator, the steep rim
    inner = from_side > band
    assert inner.sum() > 100
    assert hit[inner].mean() < 0.02, hit[inner].mean()
    assert hit.mean() < 0.35, hit.mean()


# -- canny ---------------------------------------------------------------------------------------


def test_canny_on_the_teapot_finds_the_edges_of_the_frame_as_drawn_without_it(session):
    """The edges of the luminance of the frame rendered with no post-process (so with its depth
    test), found by scikit-image: with the depth test lost, a quarter of the GPU's edges were of
    surfaces that should be hidden (doubled lines), and its lines broke into 37 pieces."""
    scene = session.load(SCENES / "outline_canny.yaml")
    o = scene.post_outline
    frame = session.frame
    frame.named["post"].keep, frame.named["post"].kept = {"canny"}, {}
    try:
        frame.render(scene)
    finally:
        frame.named["post"].keep = set()
    ours = frame.named["post"].kept["canny"][..., 0] == 1.0
    plain = session.render(session.load(SCENES / "outline_canny.yaml", ["outline=null"]))
    luminance = np.clip(plain[..., :3], 0, 1).astype(np.float64) @ [0.2126, 0.7152, 0.0722]
    theirs = canny(luminance, sigma=o.sigma, low_threshold=o.low, high_threshold=o.high)
    margin = int(4 * o.sigma + 0.5) + 2
    inner = np.zeros_like(ours)
    inner[margin:-margin, margin:-margin] = True
    ours, theirs = ours & inner, theirs & inner
    near_theirs = ndimage.distance_transform_edt(~theirs) <= 1.5
    near_ours = ndimage.distance_transform_edt(~ours) <= 1.5
    precision, recall = near_theirs[ours].mean(), near_ours[theirs].mean()
    assert theirs.sum() > 1500
    assert precision > 0.99 and recall > 0.99, (precision, recall)
    # Suppression with the direction quantised to 45 degrees agreed pixel for pixel on 86% of the
    # edge pixels once the depth test was back, and left one-pixel gaps where lines meet (23
    # pieces against scikit-image's 16); interpolated across the edge, as scikit-image does: 98%.
    agreement = (ours == theirs)[ours | theirs].mean()
    assert agreement > 0.95, agreement
    pieces = ndimage.label(ours, np.ones((3, 3)))[1]
    theirs_pieces = ndimage.label(theirs, np.ones((3, 3)))[1]
    assert pieces <= theirs_pieces + 2, (pieces, theirs_pieces)


DISK = """
camera: {{position: [0, 0, 5], projection: orthographic, height: 3}}
lights: [{{type: directional, direction: [0, 0, -1]}}]
objects: [{{mesh: sphere, detail: 96, material: {{color: [0.2, 0.2, 0.2], ka: 0}}}}]
shading: {{model: lambert}}
render: {{size: [240, 240], background: [1, 1, 1, 1], samples: 1}}
"""


def test_canny_draws_a_disk_as_one_thin_unbroken_ring(session):
    """A dark sphere on white in an orthographic view: its edge is the exact circle of radius 80
    pixels. Every edge pixel lies on it, the ring is one 8-connected piece with no gap, and along
    each ray from the centre (across the line) it is at most 2 pixels thick."""
    outline = "{method: canny, source: luminance, sigma: 1.2, low: 0.04, high: 0.12}"
    _, kept = render_post(session, outline, {"canny"}, DISK.format())
    edges = kept["canny"][..., 0] == 1.0
    yy, xx = np.mgrid[0:240, 0:240] + 0.5
    r = np.hypot(xx - 120, yy - 120)
    assert np.abs(r[edges] - 80).max() < 1.5
    assert ndimage.label(edges, np.ones((3, 3)))[1] == 1
    angles = np.arctan2(yy - 120, xx - 120)[edges]
    assert len(np.unique(np.floor((angles + np.pi) / (2 * np.pi) * 360))) == 360  # no gap anywhere
    theta = np.linspace(0, 2 * np.pi, 1440, endpoint=False)
    steps = np.arange(76, 84, 0.05)
    x = (120 + np.cos(theta)[:, None] * steps).astype(int)
    y = (120 + np.sin(theta)[:, None] * steps).astype(int)
    cells = x * 1000 + y
    thickness = [len(np.unique(c[edges[y[i], x[i]]])) for i, c in enumerate(cells)]
    assert max(thickness) <= 2, (max(thickness), np.degrees(theta[np.argmax(thickness)]))
