"""Outlines: hull rings of the asked width with no gaps at creases, wireframe silhouettes, and
passes that run only when a scene asks for them."""

from __future__ import annotations

import numpy as np
from scipy import ndimage

from lighthouse.scene import resolve, scene_from_text
from lighthouse.scene.geometry import hull_normals
from lighthouse.scene.primitives import cube

RED = [1.0, 0.0, 0.0]
SCENE = """
camera: {{position: [0, 0, 5], projection: orthographic, height: 3}}
lights: [{{type: directional, direction: [0, 0, -1]}}]
objects: [{{mesh: {mesh}, rotate: {rotate}, scale: {scale}, material: {{color: [0, 1, 0], ka: 0}},
            outline: {outline}}}]
shading: {{model: lambert}}
render: {{size: [240, 240], background: [0, 0, 1, 1]}}
"""


def render(
    session,
    mesh="sphere",
    outline="{method: hull, width: 6, color: [1, 0, 0]}",
    rotate="[0, 0, 0]",
    scale="1",
):
    scene = resolve(scene_from_text(SCENE.format(mesh=mesh, outline=outline, rotate=rotate, scale=scale)))
    return session.render(scene)


def classes(img):
    """(surface, outline, background) masks by colour: green lit surface, red outline, blue back."""
    rgb = img[..., :3]
    outline = (rgb[..., 0] > 0.9) & (rgb[..., 1] < 0.1) & (rgb[..., 2] < 0.1)
    background = (rgb[..., 2] > 0.9) & (rgb[..., 0] < 0.1)
    return ~outline & ~background, outline, background


def test_hull_ring_has_the_requested_width_in_pixels(session):
    for width in (3, 6, 10):
        img = render(session, outline=f"{{method: hull, width: {width}, color: {RED}}}")
        _, outline, _ = classes(img)
        radius = 1.0 / 3.0 * 240  # unit sphere in a 3-unit-high orthographic view
        yy, xx = np.mgrid[0:240, 0:240] + 0.5
        r = np.hypot(xx - 120, yy - 120)
        assert outline[r < radius - 2].sum() == 0  # nothing drawn over the object
        ring = r[outline]
        assert ring.min() > radius - 1.5 and ring.max() < radius + width + 1.5
        thickness = outline.sum() / (2 * np.pi * (radius + width / 2))
        assert abs(thickness - width) < 0.6, (width, thickness)
        angles = np.arctan2(yy - 120, xx - 120)[outline]
        assert len(np.unique(np.floor((angles + np.pi) / (2 * np.pi) * 90))) == 90  # no gap anywhere


def test_hull_around_a_flat_shaded_cube_does_not_split_at_the_creases(session):
    img = render(session, mesh="cube", rotate="[25, 35, 10]", scale="0.8")
    surface, _, background = classes(img)
    assert surface.sum() > 5000
    # The surface never touches the background: the outline surrounds it everywhere.
    assert not (ndimage.binary_dilation(surface) & background).any()
    # The reason: at each corner the hull normals of the three faces' vertices agree.
    mesh = cube(1)
    n = hull_normals(mesh)
    corner = np.all(np.isclose(mesh.positions, [1, 1, 1]), axis=1)
    assert corner.sum() == 3 and np.allclose(n[corner], 1 / np.sqrt(3), atol=1e-6)


def test_world_unit_hull_scales_with_the_object(session):
    img = render(session, outline=f"{{method: hull, width: 0.25, units: world, color: {RED}}}")
    _, outline, _ = classes(img)
    ring = outline.sum() / (2 * np.pi * 80 * 1.125)
    assert abs(ring - 0.25 * 80) < 1.0  # 0.25 units at 80 px per unit


def test_wireframe_draws_the_silhouette_over_the_surface(session):
    img = render(session, mesh="icosphere", outline=f"{{method: wireframe, width: 2, color: {RED}}}")
    _, outline, _ = classes(img)
    yy, xx = np.mgrid[0:240, 0:240] + 0.5
    r = np.hypot(xx - 120, yy - 120)
    assert outline.sum() > 300
    assert outline[r < 60].sum() == 0  # back-face lines inside are hidden by the front surface
    assert np.median(r[outline]) > 72  # they lie on the silhouette


def test_passes_run_only_when_asked(session):
    render(session, outline="null")
    assert session.frame.passes_run == ["forward"]
    render(session)
    assert session.frame.passes_run == ["forward", "outline"]
