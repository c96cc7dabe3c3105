"""No NaN or Inf ever reaches the image, no specular where N.L <= 0, and what the guards leave is
the right image: each case is compared with the exact reference (or with the formula evaluated in
NumPy), so a renderer that stays finite by going black, or lights the wrong thing, fails."""

from __future__ import annotations

import numpy as np
import pytest

from lighthouse.exact.rays import shade
from lighthouse.exact.scene import reference_image, reference_inputs
from lighthouse.scene import load_scene, resolve, scene_from_text
from tests.helpers import STEP, assert_close, covered


def render(session, text):
    scene = resolve(scene_from_text(text))
    return scene, session.render(scene)


ON_SURFACE = """
camera: {{position: [0, 0, 3]}}
lights:
  - {{type: point, position: [0, 0, 1], attenuation: [0, 0, 1]}}   # exactly on the sphere
  - {{type: spot, position: [1, 0, 0], direction: [-1, 0, 0], inner: 20, outer: 20}}  # on it too
  - {{type: directional, direction: [0, -0.2, -1]}}
objects: [{{mesh: sphere, detail: 64, material: {{shininess: 0}}}}]
shading: {{model: {model}, precision: {precision}}}
render: {{size: [64, 64], background: [0, 0, 0, 0]}}
"""

# Allowed (RMSE in 8-bit steps, fraction of pixels off by more than one step) on the pixels compared,
# about twice what was measured: per fragment RMSE <= 0.10 steps (half-Lambert 0.17) and no pixel
# over half a step (max 0.42); per vertex 0.15 (half-Lambert 0.50, 5% over); per face, the facets
# themselves, 1.9 (half-Lambert 4.2), most pixels over a step (61%, half-Lambert 85%: allowed 70%, 90%).
# Half-Lambert wraps the 1/d^2 light from the surface point round the whole sphere, where its
# gradient is steep.
ON_SURFACE_BOUNDS = {
    ("face", False): (4.0, 0.7),  # measured 1.90 steps, 0.613 over (lambert)
    ("face", True): (8.0, 0.9),  # measured 4.16 steps, 0.847 over
    ("vertex", False): (0.3, 0.0),  # measured 0.148 steps (lambert)
    ("vertex", True): (1.0, 0.1),  # measured 0.497 steps, 0.052 over
    ("fragment", False): (0.2, 0.0),  # measured 0.099 steps (lambert)
    ("fragment", True): (0.35, 0.0),  # measured 0.165 steps
}


@pytest.mark.parametrize("model", ["lambert", "half-lambert", "phong", "blinn-phong"])
@pytest.mark.parametrize("precision", ["face", "vertex", "fragment"])
def test_shininess_zero_and_lights_on_the_surface_stay_finite_and_match_the_reference(
    session, model, precision
):
    """A point light with attenuation 1/d^2 and a hard-edged spot (inner = outer), both exactly on
    the sphere, a directional light, and shininess 0 (x^0 = 1). Compared with the exact reference
    away from where a tessellated sphere must differ from the exact one: within 0.5 of either light
    (the facets around a light on the surface are lit by their own N.L, with 1/d^2 huge but finite;
    tests/stability/test_light_on_surface.py), within 0.1 of a terminator (shininess 0 makes the
    specular step from ks to 0 there) and within 3 degrees of the spot's hard edge."""
    scene, img = render(session, ON_SURFACE.format(model=model, precision=precision))
    assert np.isfinite(img).all()
    ref = reference_image(scene)
    assert np.isfinite(ref.rgba).all()
    P, N = ref.position, ref.normal
    mask = covered(img, ref.mask)
    for light in scene.lights:
        if light.type == "directional":
            L = -np.asarray(light.direction) / np.linalg.norm(light.direction)
        else:
            mask &= np.linalg.norm(P - light.position, axis=-1) > 0.5
            L = light.position - P
            L = L / np.linalg.norm(L, axis=-1, keepdims=True)
            if light.type == "spot":
                axis = np.asarray(light.direction) / np.linalg.norm(light.direction)
                angle = np.degrees(np.arccos(np.clip(np.sum(-L * axis, axis=-1), -1, 1)))
                mask &= np.abs(angle - light.outer) > 3.0
        mask &= np.abs(np.sum(N * L, axis=-1)) > 0.1
    assert mask.sum() > 1000, mask.sum()
    # The set-up: the compared pixels are lit (an all-black image is far from the reference).
    assert ref.rgba[..., :3][mask].max() > 0.5
    rmse, frac = ON_SURFACE_BOUNDS[(precision, model == "half-lambert")]
    assert_close(f"on_surface_{model}_{precision}", img, ref.rgba, mask, rmse=rmse * STEP, frac=frac)


BAD_OBJ = (
    "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 2 0 0\nv -1 -1 0\nv 1 -1 0\n"
    "vn 0 0 0\nvn 0 0 1\nvn 0 0 -1\n"
    "f 1//1 2//2 3//2\nf 1//2 2//2 4//2\nf 1//1 1//1 1//1\nf 5//3 6//3 1//3\n"
)
# The two triangles of non-zero area, in the plane z = 0 (x, y of their vertices).
GOOD_TRIANGLES = (((0, 0), (1, 0), (0, 1)), ((-1, -1), (1, -1), (0, 0)))

EXACT_PLANE = """
camera: {{position: {position}, target: {target}, up: {up}, fov: {fov}}}
lights: [{{type: point, position: {light}}}]
objects: [{{mesh: plane, rotate: [90, 0, 0]}}]   # the plane y = 0 turned into z = 0, normal +z
render: {{size: [128, 128], background: [0, 0, 0, 0]}}
"""


def _barycentric(p: np.ndarray, tri) -> np.ndarray:
    (ax, ay), (bx, by), (cx, cy) = tri
    det = (by - cy) * (ax - cx) + (cx - bx) * (ay - cy)
    u = ((by - cy) * (p[..., 0] - cx) + (cx - bx) * (p[..., 1] - cy)) / det
    v = ((cy - ay) * (p[..., 0] - cx) + (ax - cx) * (p[..., 1] - cy)) / det
    return np.stack([u, v, 1 - u - v], axis=-1)


@pytest.mark.parametrize("precision", ["face", "vertex", "fragment"])
def test_degenerate_and_zero_normal_triangles_stay_finite_and_exact(session, tmp_path, precision):
    """Zero-area triangles (collinear, one point), vertices used by them alone (their area-weighted
    normal is 0, and reaches the GPU as 0), a zero and a flipped normal in the file (trimesh
    replaces both with the faces' own): what is drawn is the two good triangles in z = 0, lit as
    the exact plane. Per face and per fragment that is the reference's plane; per vertex, the
    Blinn-Phong value at the three vertices interpolated across each triangle (in NumPy with the
    reference's formula; 16 steps from the per-pixel value at most). Measured: at most 0.001 step
    apart; allowed 0.01 step RMSE (the floor), no pixel over one step."""
    (tmp_path / "bad.obj").write_text(BAD_OBJ)
    (tmp_path / "s.yaml").write_text(
        "objects: [{mesh: bad.obj}]\nrender: {size: [128, 128], background: [0, 0, 0, 0]}\n"
    )
    scene = resolve(load_scene(tmp_path / "s.yaml", [f"shading.precision={precision}"]))
    img = session.render(scene)
    assert np.isfinite(img).all()
    assert (np.linalg.norm(scene.nodes[0].mesh.normals, axis=-1) == 0).any()  # zero normals drawn
    (light,) = scene.lights

    def vec(v) -> str:
        return "[" + ", ".join(repr(float(x)) for x in v) + "]"

    view = scene.view
    plane = resolve(
        scene_from_text(
            EXACT_PLANE.format(
                position=vec(view.position),
                target=vec(view.target),
                up=vec(view.up),
                fov=view.camera.fov,
                light=vec(light.position),
            )
        )
    )
    ref = reference_image(plane)
    expected = ref.rgba.copy()
    inside = np.zeros(ref.mask.shape, bool)
    for tri in GOOD_TRIANGLES:
        b = _barycentric(np.nan_to_num(ref.position), tri)
        here = ref.mask & (b >= 0).all(axis=-1)
        inside |= here
        if precision == "vertex":  # Gouraud: the vertex colours, interpolated
            _, (obj,), lights = reference_inputs(plane)
            corners = np.array([[x, y, 0.0] for x, y in tri])
            colors = shade(obj.model, corners, [0, 0, 1], view.position - corners, obj.material, lights)
            expected[..., :3][here] = b[here] @ colors
    mask = covered(img, inside)
    assert mask.sum() > 500, mask.sum()
    assert expected[..., :3][mask].min() > 0.1  # lit: not the ambient, not black
    # measured 0.00009 steps (vertex); the 0.01 floor
    assert_close(f"degenerate_{precision}", img, expected, mask, rmse=0.01 * STEP, frac=0.0)


def test_no_specular_where_the_light_is_behind_the_surface(session):
    """A plane lit from below and seen from above: N.L < 0 everywhere, so phong gives ambient only
    (a specular term (V.R)^a would be positive here without the N.L guard)."""
    text = """
camera: {position: [0, 3, 0.01], target: [0, 0, 0]}
lights: [{type: point, position: [0, -0.05, 0]}]
objects: [{mesh: plane, material: {color: [0.5, 0.5, 0.5], ka: 0.1, ks: 1, shininess: 1}}]
shading: {model: phong, two_sided: false}
render: {size: [64, 64], background: [0, 0, 0, 0]}
"""
    _, img = render(session, text)
    lit = img[..., :3][img[..., 3] > 0]
    assert lit.size > 1000
    np.testing.assert_allclose(lit, 0.05, atol=1e-6)  # ka * albedo, nothing more
