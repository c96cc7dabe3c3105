"""Area lights (rect, disk): the GLSL's clipped closed form against the exact NumPy reference on a
floor near the light, facing it and tilted, in every lighting space; the reference's closed form
against brute-force quadrature over the emitter and against the small-light limit."""

from __future__ import annotations

import math
from types import SimpleNamespace

import numpy as np
import pytest

from lighthouse.exact import area as reference_area
from lighthouse.exact.scene import reference_image
from lighthouse.scene import resolve, scene_from_text
from tests.helpers import STEP, assert_close, covered

FLOOR = """
camera: {{position: [0, 3, 3.5], target: [0, 0, 0], fov: 50}}
lights: [{light}]
objects: [{{mesh: plane, detail: 16, scale: 2, rotate: [{tilt}, 0, 0],
           material: {{color: [0.9, 0.8, 0.7], ka: 0.1, kd: 0.8, ks: 0.4, shininess: 16}}}}]
shading: {{model: {model}, space: {space}, precision: {precision}}}
render: {{size: [{px}, {px}], background: [0, 0, 0, 0]}}
"""
# Facing: near the floor (0.6 above it, 1.2 wide) and turned a little. Tilted: the floor turned 25
# degrees and the light low and steep, through the floor's plane, so that the polygon crosses the
# horizon of every floor point (a plane's horizon is the plane).
RECT = "{type: rect, position: [0, 0.6, 0], direction: [0, -1, 0.3], up: [0, 0, -1], size: [1.2, 0.8], intensity: 0.6}"
LOW_RECT = "{type: rect, position: [0, 0.25, -0.6], direction: [0, -0.6, 1], up: [0, 1, 0], size: [1.2, 0.8], intensity: 0.6}"
DISK = "{type: disk, position: [0.2, 0.5, 0], direction: [0.2, -1, 0.3], up: [0, 0, -1], radius: 0.5, intensity: 0.5}"
LOW_DISK = "{type: disk, position: [0.2, 0.25, -0.6], direction: [0.2, -0.6, 1], up: [0, 1, 0], radius: 0.5, intensity: 0.5}"
CASES = {"facing": (0, RECT, DISK), "tilted": (25, LOW_RECT, LOW_DISK)}
SPACES = ("object", "world", "eye", "screen")


def scene(light: str, tilt: float = 0.0, model: str = "lambert", space: str = "world", **kw):
    opts = {"precision": "fragment", "px": 128, **kw}
    return resolve(scene_from_text(FLOOR.format(light=light, tilt=tilt, model=model, space=space, **opts)))


def straddling(ref, light) -> np.ndarray:
    """Floor pixels whose tangent plane cuts the light's polygon (the horizon clipping is at work)."""
    v = reference_area.polygon(light)[None] - ref.position[ref.mask][:, None]
    h = np.einsum("mkj,mj->mk", v, ref.normal[ref.mask])
    return (h.max(axis=1) > 0) & (h.min(axis=1) < 0)


@pytest.mark.parametrize("case", CASES)
@pytest.mark.parametrize("space", SPACES)
def test_rect_lambert_is_the_exact_clipped_irradiance(session, space, case):
    tilt, light, _ = CASES[case]
    sc = scene(light, tilt, space=space)
    img, ref = session.render(sc), reference_image(sc)
    if tilt:
        assert straddling(ref, sc.lights[0]).mean() > 0.9
    assert ref.rgba[..., :3][ref.mask].max() < 1.0  # no clipping of the colour hides an error
    # measured 0.0100 steps (screen-facing); 3x
    assert_close(f"rect-{space}-{case}", img, ref.rgba, covered(img, ref.mask), rmse=0.030 * STEP, frac=0.001)


@pytest.mark.parametrize("case", CASES)
@pytest.mark.parametrize("space", ["world", "screen"])
def test_disk_lambert_is_the_exact_clipped_irradiance(session, space, case):
    """The GLSL's disk is a 32-gon of the disk's area, the reference's a 512-gon on the circle."""
    tilt, _, light = CASES[case]
    sc = scene(light, tilt, space=space, px=96)
    img, ref = session.render(sc), reference_image(sc)
    if tilt:
        assert straddling(ref, sc.lights[0]).mean() > 0.9
    # measured 0.0169 steps (screen-tilted); 3x
    assert_close(f"disk-{space}-{case}", img, ref.rgba, covered(img, ref.mask), rmse=0.051 * STEP, frac=0.001)


def _light(kind: str, **kw):
    base = {"position": (0.0, 0.6, 0.0), "direction": (0.0, -1.0, 0.3), "up": (0.0, 0.0, -1.0)}
    return SimpleNamespace(type=kind, **{**base, **kw})


@pytest.mark.parametrize(
    "light", [_light("rect", size=(1.2, 0.8)), _light("disk", radius=0.5)], ids=["rect", "disk"]
)
def test_closed_form_matches_quadrature_over_the_emitter(light):
    """N.F against a 64 x 64 stratified grid of cells on the emitter, at points near it, far from it,
    tilted and cut by the horizon: within 0.2% of the largest value (the grid's own error)."""
    rng = np.random.default_rng(7)
    P = np.column_stack(
        [rng.uniform(-1.5, 1.5, 300), rng.uniform(-0.4, 0.3, 300), rng.uniform(-1.5, 1.5, 300)]
    )
    N = rng.normal(size=(300, 3)) + [0, 2.0, 0]
    N /= np.linalg.norm(N, axis=1, keepdims=True)
    closed = np.sum(reference_area.vector_irradiance(P, N, light) * N, axis=1)
    brute = reference_area.quadrature(P, N, light, 64)
    v = reference_area.polygon(light)[None] - P[:, None]
    h = np.einsum("mkj,mj->mk", v, N)
    assert ((h.max(axis=1) > 0) & (h.min(axis=1) < 0)).sum() > 30  # clipped points are among them
    assert closed.max() > 0.3
    np.testing.assert_allclose(closed, brute, atol=2e-3 * closed.max())


def test_reference_disk_on_its_axis_is_the_exact_disk():
    """On the axis of a disk facing the point: E/L = pi r^2 / (r^2 + h^2) (the exact disk)."""
    light = SimpleNamespace(type="disk", position=(0, 0, 0), direction=(0, 0, 1), up=(0, 1, 0), radius=0.5)
    h = np.array([0.05, 0.3, 1.0, 4.0])
    P = np.column_stack([0 * h, 0 * h, h])
    N = np.tile([0.0, 0.0, -1.0], (4, 1))
    got = np.sum(reference_area.vector_irradiance(P, N, light) * N, axis=1)
    np.testing.assert_allclose(got, math.pi * 0.25 / (0.25 + h**2), rtol=3e-5)


SMALL = "{{type: {kind}, position: [0.3, 2.5, -0.4], direction: [0.3, -1, 0.5], up: [0, 0, -1], {extent}, intensity: {i}}}"


@pytest.mark.parametrize(
    "kind,extent,area", [("rect", "size: [0.02, 0.01]", 2e-4), ("disk", "radius: 0.01", math.pi * 1e-4)]
)
def test_a_small_far_light_is_a_point_light_of_its_area(session, kind, extent, area):
    """albedo * L * A cos(light) cos(surface) / d^2, GL and reference, on the tilted floor."""
    sc = scene(SMALL.format(kind=kind, extent=extent, i=round(1.0 / area)), 20, px=96)
    img, ref = session.render(sc), reference_image(sc)
    li = sc.lights[0]
    d = np.asarray(li.position) - ref.position[ref.mask]
    d2 = np.sum(d * d, axis=1)
    cos_s = np.maximum(np.sum(d * ref.normal[ref.mask], axis=1), 0) / np.sqrt(d2)
    cos_l = np.maximum(-d @ li.direction, 0) / np.sqrt(d2)
    radiance = round(1.0 / area)
    limit = np.zeros(ref.rgba.shape[:2] + (4,))
    limit[ref.mask, :3] = np.outer(radiance * area * cos_s * cos_l / d2, [0.9, 0.8, 0.7])
    limit[..., 3] = ref.mask
    assert limit[..., 0].max() > 0.1
    # measured 0.00048 steps (disk); the 0.01 floor
    assert_close(f"small-{kind}-ref", ref.rgba, limit, ref.mask, rmse=0.01 * STEP, frac=0.0)
    # measured 0.0098 steps (disk); 3x
    assert_close(f"small-{kind}-gl", img, limit, covered(img, ref.mask), rmse=0.030 * STEP, frac=0.001)


def test_the_back_of_the_emitter_is_dark(session):
    """One-sided: a light facing away from the floor adds exactly nothing."""
    up = RECT.replace("direction: [0, -1, 0.3]", "direction: [0, 1, 0.3]")
    img = session.render(scene(up, 0))
    assert img[..., 3].sum() > 1000 and np.all(img[..., :3][img[..., 3] > 0] == 0.0)


@pytest.mark.parametrize("case", CASES)
@pytest.mark.parametrize("model", ["half-lambert", "phong", "blinn-phong", "cel", "gooch", "cel-gooch"])
def test_every_model_under_an_area_light_is_its_defined_meaning(session, model, case):
    """docs/conventions.md: the light is one direction F/|F| of radiance L |F| (F cut to the horizon
    for the max(0, N.L) models, whole for the others), so each model's formula reads its I' from F;
    the reference evaluates that definition in NumPy."""
    tilt, light, _ = CASES[case]
    sc = scene(light, tilt, model=model)
    img, ref = session.render(sc), reference_image(sc)
    assert ref.rgba[..., :3][ref.mask].max() > 0.5
    # measured 0.00009 steps (blinn-phong-facing); the 0.01 floor
    assert_close(f"area-{model}-{case}", img, ref.rgba, covered(img, ref.mask), rmse=0.01 * STEP, frac=0.001)


def test_per_face_and_per_vertex_under_an_area_light(session):
    """Per face: the fragment path with the face's flat normal, so a floor is exact. Per vertex: the
    closed form at the vertices, interpolated (Gouraud): on a fine floor facing the light within a
    quarter step RMSE (measured 0.08 at detail 64; 1.3 at 16); where the light touches the surface
    it fails (tests/stability/test_area_light_gouraud.py)."""
    # measured 0.0001 steps per face (the 0.01 floor), 0.082 per vertex (3x)
    for precision, detail, rmse in (("face", 16, 0.01), ("vertex", 64, 0.25)):
        text = FLOOR.format(light=RECT, tilt=0, model="lambert", space="world", precision=precision, px=128)
        sc = resolve(scene_from_text(text.replace("detail: 16", f"detail: {detail}")))
        img, ref = session.render(sc), reference_image(sc)
        assert_close(f"area-{precision}", img, ref.rgba, covered(img, ref.mask), rmse=rmse * STEP, frac=0.01)
