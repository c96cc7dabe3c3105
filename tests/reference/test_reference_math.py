"""The exact NumPy reference against hand-computed geometry and the formulas of conventions.md."""

from __future__ import annotations

import math

import numpy as np
import pytest

from lighthouse.exact.rays import (
    RefCamera,
    RefLight,
    RefMaterial,
    RefObject,
    camera_rays,
    projection_matrix,
    render_reference,
    shade,
    view_matrix,
)

WHITE = (1.0, 1.0, 1.0)
MAT = RefMaterial(color=(0.8, 0.4, 0.2), ka=0.1, kd=0.7, ks=0.3, shininess=32.0)
CAM = RefCamera(position=(0.0, 0.0, 5.0), target=(0.0, 0.0, 0.0), up=(0.0, 1.0, 0.0))
FROM_CAMERA = RefLight(type="directional", color=WHITE, direction=(0.0, 0.0, -1.0))


def sphere(model="phong", matrix=None, material=MAT, **kw) -> RefObject:
    return RefObject("sphere", np.eye(4) if matrix is None else matrix, material, model, **kw)


def translate(x, y, z) -> np.ndarray:
    m = np.eye(4)
    m[:3, 3] = (x, y, z)
    return m


def ndc(i, j, w, h) -> tuple[float, float]:
    return (i + 0.5) / w * 2 - 1, 1 - (j + 0.5) / h * 2


def ray_dir(camera, i, j, w, h) -> np.ndarray:
    """Hand-built ray for a camera at +z looking down -z with up +y."""
    x, y = ndc(i, j, w, h)
    ty = math.tan(math.radians(camera.fov) / 2)
    d = np.array([x * ty * w / h, y * ty, -1.0])
    return d / np.linalg.norm(d)


def unit_sphere_hit(o, d) -> np.ndarray:
    b = o @ d
    c = o @ o - 1
    return o + (-b - math.sqrt(b * b - c)) * d


def test_centre_pixel_phong_is_ambient_plus_diffuse_plus_specular():
    img = render_reference(CAM, [sphere("phong")], [FROM_CAMERA], (101, 101))
    albedo = np.array(MAT.color)
    expected = MAT.ka * albedo + MAT.kd * albedo + MAT.ks
    np.testing.assert_allclose(img.rgba[50, 50, :3], expected, atol=1e-6)
    assert img.rgba[50, 50, 3] == 1.0
    np.testing.assert_allclose(img.position[50, 50], [0, 0, 1], atol=1e-12)
    np.testing.assert_allclose(img.normal[50, 50], [0, 0, 1], atol=1e-12)


def test_lambert_at_a_known_pixel_matches_hand_geometry():
    w, h, i, j = 160, 120, 97, 41
    light = RefLight(type="directional", color=(1.0, 0.9, 0.5), intensity=1.5, direction=(-1.0, -2.0, -0.5))
    img = render_reference(CAM, [sphere("lambert")], [light], (w, h))
    p = unit_sphere_hit(np.array(CAM.position), ray_dir(CAM, i, j, w, h))
    n = p / np.linalg.norm(p)
    L = -np.array(light.direction) / np.linalg.norm(light.direction)
    expected = np.array(light.color) * 1.5 * np.array(MAT.color) * max(0.0, n @ L)
    assert n @ L > 0.2
    np.testing.assert_allclose(img.position[j, i], p, atol=1e-12)
    np.testing.assert_allclose(img.normal[j, i], n, atol=1e-12)
    np.testing.assert_allclose(img.rgba[j, i, :3], expected, atol=1e-6)


def test_silhouette_matches_the_projected_sphere():
    w, h = 200, 150
    img = render_reference(CAM, [sphere("lambert")], [FROM_CAMERA], (w, h))
    # A ray hits the sphere iff its angle to the axis is below asin(1/5): tan = 1/sqrt(24).
    ty = math.tan(math.radians(CAM.fov) / 2)
    x, y = np.meshgrid((np.arange(w) + 0.5) / w * 2 - 1, 1 - (np.arange(h) + 0.5) / h * 2)
    radial = np.hypot(x * ty * w / h, y * ty)
    limit = 1 / math.sqrt(24)
    clear = np.abs(radial - limit) > 1e-9
    assert np.array_equal(img.mask[clear], (radial < limit)[clear])
    r_px = limit / ty * h / 2
    column = img.mask[:, w // 2].sum()
    assert abs(column - 2 * r_px) <= 2
    assert np.all(img.rgba[~img.mask] == np.array([0, 0, 0, 1], dtype=np.float32))
    assert np.all(img.object_index[~img.mask] == -1)
    assert np.isnan(img.position[~img.mask]).all() and np.isnan(img.normal[~img.mask]).all()


@pytest.mark.parametrize("projection", ["perspective", "orthographic"])
def test_projection_maps_hits_to_their_pixel_ndc(projection):
    cam = RefCamera(
        (3.0, 2.0, 4.0), (0.2, -0.1, 0.0), (0.0, 1.0, 0.0), fov=50, projection=projection, height=3
    )
    w, h = 64, 48
    ell = np.diag([1.5, 0.8, 1.0, 1.0])
    ell[:3, 3] = (0.1, 0.2, -0.3)
    img = render_reference(cam, [sphere(matrix=ell)], [FROM_CAMERA], (w, h))
    js, is_ = np.nonzero(img.mask)
    assert len(js) > 200
    p = np.c_[img.position[js, is_], np.ones(len(js))]
    clip = (projection_matrix(cam, w / h) @ view_matrix(cam) @ p.T).T
    got = clip[:, :3] / clip[:, 3:]
    x, y = ndc(is_, js, w, h)
    np.testing.assert_allclose(got[:, 0], x, atol=1e-9)
    np.testing.assert_allclose(got[:, 1], y, atol=1e-9)
    assert np.all(np.abs(got[:, 2]) <= 1)


def test_view_and_projection_matrices_match_glu():
    cam = RefCamera((1.0, 2.0, 3.0), (1.0, 2.0, 0.0), (0.0, 1.0, 0.0), fov=90, near=1, far=3)
    expected_view = np.eye(4)
    expected_view[:3, 3] = (-1, -2, -3)
    np.testing.assert_allclose(view_matrix(cam), expected_view, atol=1e-15)
    expected_proj = np.array([[0.5, 0, 0, 0], [0, 1, 0, 0], [0, 0, -2, -3], [0, 0, -1, 0]])
    np.testing.assert_allclose(projection_matrix(cam, 2.0), expected_proj, atol=1e-15)
    ortho = RefCamera(
        (0.0, 0.0, 0.0), (0.0, 0.0, -1.0), (0.0, 1.0, 0.0), near=1, far=3, projection="orthographic"
    )
    expected_ortho = np.array([[0.5, 0, 0, 0], [0, 1, 0, 0], [0, 0, -1, -2], [0, 0, 0, 1]])
    np.testing.assert_allclose(projection_matrix(ortho, 2.0), expected_ortho, atol=1e-15)


def test_perspective_rays_start_at_the_eye_and_are_unit():
    o, d = camera_rays(CAM, (8, 6))
    assert o.shape == d.shape == (6, 8, 3)
    np.testing.assert_allclose(o, np.broadcast_to(CAM.position, o.shape))
    np.testing.assert_allclose(np.linalg.norm(d, axis=-1), 1.0, atol=1e-15)
    np.testing.assert_allclose(d[0, 0], ray_dir(CAM, 0, 0, 8, 6), atol=1e-15)
    assert d[0, 0, 0] < 0 < d[0, 0, 1]  # top-left pixel looks left and up


def test_orthographic_rays_are_parallel_and_fill_the_box():
    cam = RefCamera((0.0, 0.0, 5.0), (0.0, 0.0, 0.0), (0.0, 1.0, 0.0), projection="orthographic", height=4)
    w, h = 80, 40
    o, d = camera_rays(cam, (w, h))
    np.testing.assert_allclose(d, np.broadcast_to([0, 0, -1], d.shape), atol=1e-15)
    np.testing.assert_allclose(o[0, 0], [(0.5 / w * 2 - 1) * 4, (1 - 0.5 / h * 2) * 2, 5], atol=1e-12)
    img = render_reference(cam, [sphere("lambert")], [FROM_CAMERA], (w, h))
    x, y = o[..., 0], o[..., 1]
    clear = np.abs(np.hypot(x, y) - 1) > 1e-9
    assert np.array_equal(img.mask[clear], (np.hypot(x, y) < 1)[clear])
    # V is -view direction everywhere: lambert from the camera equals albedo * n_z.
    n_z = np.sqrt(np.clip(1 - x**2 - y**2, 0, None))
    np.testing.assert_allclose(img.rgba[img.mask][:, 0], (MAT.color[0] * n_z)[img.mask], atol=1e-6)


def test_orthographic_specular_uses_a_constant_view_vector():
    cam = RefCamera((0.0, 0.0, 5.0), (0.0, 0.0, 0.0), (0.0, 1.0, 0.0), projection="orthographic", height=4)
    mat = RefMaterial(WHITE, ka=0.0, kd=0.0, ks=1.0, shininess=10.0)
    img = render_reference(cam, [sphere("phong", material=mat)], [FROM_CAMERA], (41, 41))
    n = img.normal[img.mask]
    # L = V = +z: R = 2 n_z n - z, so R.V = 2 n_z^2 - 1.
    expected = np.maximum(2 * n[:, 2] ** 2 - 1, 0) ** 10
    np.testing.assert_allclose(img.rgba[img.mask][:, 1], expected, atol=1e-6)


def test_plane_seen_from_below_flips_its_normal_when_two_sided():
    cam = RefCamera((0.0, -4.0, 0.0), (0.0, 0.0, 0.0), (0.0, 0.0, 1.0))
    below = RefLight(type="directional", color=WHITE, direction=(0.0, 1.0, 0.0))
    plane = RefObject("plane", np.diag([1.2, 1.0, 0.8, 1.0]), MAT, "lambert")
    img = render_reference(cam, [plane], [below], (32, 32))
    assert img.mask.sum() > 100 and not img.mask.all()
    np.testing.assert_allclose(img.normal[img.mask], np.broadcast_to([0, -1, 0], (img.mask.sum(), 3)))
    np.testing.assert_allclose(
        img.rgba[img.mask][:, :3], np.broadcast_to(MAT.color, (img.mask.sum(), 3)), atol=1e-6
    )
    np.testing.assert_allclose(img.position[img.mask][:, 1], 0.0, atol=1e-12)
    one_sided = RefObject("plane", plane.matrix, MAT, "lambert", two_sided=False)
    img = render_reference(cam, [one_sided], [below], (32, 32))
    np.testing.assert_allclose(img.normal[img.mask], np.broadcast_to([0, 1, 0], (img.mask.sum(), 3)))
    assert np.all(img.rgba[img.mask][:, :3] == 0)
    # Seen from above the normal stays +Y.
    above = RefCamera((0.0, 4.0, 0.0), (0.0, 0.0, 0.0), (0.0, 0.0, 1.0))
    img = render_reference(above, [plane], [below], (32, 32))
    np.testing.assert_allclose(img.normal[img.mask], np.broadcast_to([0, 1, 0], (img.mask.sum(), 3)))


def test_plane_extent_is_the_unit_square():
    cam = RefCamera((0.0, 5.0, 0.0), (0.0, 0.0, 0.0), (0.0, 0.0, -1.0), projection="orthographic", height=4)
    plane = RefObject("plane", np.eye(4), MAT, "lambert")
    img = render_reference(cam, [plane], [FROM_CAMERA], (40, 40))
    assert img.mask.sum() == 20 * 20 and img.mask[10:30, 10:30].all()


def test_spot_light_outside_its_cone_gives_exactly_zero():
    mat = RefMaterial(MAT.color, ka=0.0, kd=0.7, ks=0.3, shininess=8.0)
    away = RefLight(type="spot", color=WHITE, position=(0.0, 0.0, 3.0), direction=(0.0, 1.0, 0.0))
    img = render_reference(CAM, [sphere("phong", material=mat)], [away], (64, 64))
    assert img.mask.any() and np.all(img.rgba[img.mask][:, :3] == 0)
    toward = RefLight(type="spot", color=WHITE, position=(0.0, 0.0, 3.0), direction=(0.0, 0.0, -1.0))
    img = render_reference(CAM, [sphere("phong", material=mat)], [toward], (64, 64))
    assert img.rgba[32, 32, 0] > 0.5


def test_spot_cone_is_the_documented_smoothstep():
    P = np.zeros((4, 3))
    N = np.broadcast_to([0.0, 1.0, 0.0], P.shape)
    angles = np.radians([10.0, 20.0, 24.0, 30.0])  # inside, between, between, outside
    pos = np.c_[np.sin(angles), np.cos(angles), np.zeros(4)]
    mat = RefMaterial(WHITE, 0.0, 1.0, 0.0, 1.0)
    got = [
        shade("lambert", P[k], N[k], N[k], mat, [RefLight("spot", WHITE, position=tuple(pos[k]))])[0]
        for k in range(4)
    ]
    ci, co = math.cos(math.radians(15)), math.cos(math.radians(25))
    t = np.clip((np.cos(angles) - co) / (ci - co), 0, 1)
    expected = t * t * (3 - 2 * t) * np.cos(angles)  # direction (0,-1,0) points down onto P; NL = cos
    np.testing.assert_allclose(got, expected, atol=1e-12)
    assert got[0] == pytest.approx(math.cos(angles[0])) and got[3] == 0.0
    hard = RefLight("spot", WHITE, position=tuple(pos[1]), inner=20.5, outer=20.5)
    assert shade("lambert", P[1], N[1], N[1], mat, [hard])[0] > 0.9
    hard = RefLight("spot", WHITE, position=tuple(pos[1]), inner=19.5, outer=19.5)
    assert shade("lambert", P[1], N[1], N[1], mat, [hard])[0] == 0.0


def test_point_light_attenuation():
    mat = RefMaterial(WHITE, 0.0, 1.0, 0.0, 1.0)
    light = RefLight(
        "point", (1.0, 0.5, 0.25), intensity=2.0, position=(0.0, 3.0, 4.0), attenuation=(1.0, 0.5, 0.25)
    )
    got = shade("lambert", [0, 0, 0], [0, 1, 0], [0, 0, 1], mat, [light])
    expected = np.array(light.color) * 2.0 / (1 + 0.5 * 5 + 0.25 * 25) * 0.6
    np.testing.assert_allclose(got, expected, atol=1e-12)


def test_half_lambert_is_positive_on_the_unlit_side():
    side = RefLight(type="directional", color=WHITE, direction=(-1.0, 0.0, 0.0))  # light at +x
    w = h = 64
    half = render_reference(CAM, [sphere("half-lambert")], [side], (w, h))
    lam = render_reference(CAM, [sphere("lambert")], [side], (w, h))
    j, i = 32, 22  # left half of the sphere: N.L < 0
    n = half.normal[j, i]
    assert n[0] < -0.3
    assert lam.rgba[j, i, 0] == 0.0
    np.testing.assert_allclose(half.rgba[j, i, :3], np.array(MAT.color) * (0.5 * n[0] + 0.5), atol=1e-6)
    assert np.all(half.rgba[half.mask][:, 0] > 0)


def test_blinn_phong_highlight_width_is_similar_to_phong():
    mat = RefMaterial(WHITE, ka=0.0, kd=0.0, ks=1.0, shininess=40.0)
    size = (201, 201)
    ph = render_reference(CAM, [sphere("phong", material=mat)], [FROM_CAMERA], size)
    bp = render_reference(CAM, [sphere("blinn-phong", material=mat, blinn_exponent=4.0)], [FROM_CAMERA], size)
    n_ph = (ph.rgba[..., 0] > 0.5).sum()
    n_bp = (bp.rgba[..., 0] > 0.5).sum()
    assert n_ph > 50
    assert 0.8 < n_bp / n_ph < 1.25
    b1 = render_reference(CAM, [sphere("blinn-phong", material=mat, blinn_exponent=1.0)], [FROM_CAMERA], size)
    assert (b1.rgba[..., 0] > 0.5).sum() > 2.5 * n_ph  # without the factor 4 the highlight is wider


def test_blinn_phong_specular_formula():
    mat = RefMaterial(WHITE, ka=0.0, kd=0.0, ks=1.0, shininess=5.0)
    th = math.radians(30)
    light = RefLight("directional", WHITE, direction=(0.0, -1.0, 0.0))  # L = +y
    V = [math.sin(th), math.cos(th), 0.0]
    N = [0.0, 1.0, 0.0]
    hv = np.array([V[0], V[1] + 1, 0]) / np.linalg.norm([V[0], V[1] + 1, 0])
    got = shade("blinn-phong", [0, 0, 0], N, V, mat, [light], blinn_exponent=3.0)
    np.testing.assert_allclose(got, hv[1] ** 15, atol=1e-12)
    got = shade("phong", [0, 0, 0], N, V, mat, [light])
    np.testing.assert_allclose(got, math.cos(th) ** 5, atol=1e-12)


def test_no_specular_on_the_unlit_side():
    mat = RefMaterial(WHITE, ka=0.0, kd=0.0, ks=1.0, shininess=0.0)
    light = RefLight("directional", WHITE, direction=(0.0, 1.0, 0.0))  # L = -y, N = +y
    for model in ("phong", "blinn-phong"):
        assert np.all(shade(model, [0, 0, 0], [0, 1, 0], [0, -1, 0], mat, [light]) == 0)


def test_no_nan_for_degenerate_inputs():
    zero_shine = RefMaterial(MAT.color, 0.1, 0.7, 0.3, 0.0)
    on_surface = RefLight("point", WHITE, position=(0.0, 0.0, 1.0), attenuation=(0.0, 0.0, 1.0))
    spot_on = RefLight("spot", WHITE, position=(0.0, 0.0, 1.0), inner=30, outer=30)
    lights = [on_surface, spot_on, FROM_CAMERA]
    for model in ("lambert", "half-lambert", "phong", "blinn-phong"):
        img = render_reference(CAM, [sphere(model, material=zero_shine)], lights, (33, 33))
        assert np.isfinite(img.rgba).all()
    # shininess 0: x^0 = 1 on the lit side, so the centre is ka*albedo + kd*albedo + ks.
    img = render_reference(CAM, [sphere("phong", material=zero_shine)], [FROM_CAMERA], (33, 33))
    albedo = np.array(MAT.color)
    np.testing.assert_allclose(img.rgba[16, 16, :3], 0.1 * albedo + 0.7 * albedo + 0.3, atol=1e-6)
    zeros = np.zeros((5, 3))
    for model in ("lambert", "half-lambert", "phong", "blinn-phong"):
        out = shade(model, zeros, zeros, zeros, MAT, [on_surface, spot_on, FROM_CAMERA])
        assert out.shape == (5, 3) and np.isfinite(out).all()
    np.testing.assert_allclose(
        shade("phong", zeros, zeros, zeros, MAT, [FROM_CAMERA]), np.broadcast_to(0.1 * albedo, (5, 3))
    )


def test_ellipsoid_normals_use_the_inverse_transpose():
    m = translate(0.3, -0.2, 0.0) @ np.diag([2.0, 1.0, 0.5, 1.0])
    img = render_reference(CAM, [sphere("lambert", matrix=m)], [FROM_CAMERA], (96, 64))
    q = img.position[img.mask] - [0.3, -0.2, 0.0]
    np.testing.assert_allclose((q / [2.0, 1.0, 0.5]) ** 2 @ np.ones(3), 1.0, atol=1e-12)
    grad = q / [4.0, 1.0, 0.25]  # gradient of x^2/4 + y^2 + z^2/0.25
    grad /= np.linalg.norm(grad, axis=1, keepdims=True)
    np.testing.assert_allclose(img.normal[img.mask], grad, atol=1e-12)
    assert not np.allclose(q / np.linalg.norm(q, axis=1, keepdims=True), grad, atol=1e-3)
    # Rotated 90 degrees about z: the long axis is now y, so the gradient is (x, y/4, z/0.25).
    rz = np.array([[0.0, -1, 0, 0], [1, 0, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]])
    img = render_reference(CAM, [sphere("lambert", matrix=rz @ np.diag([2.0, 1.0, 0.5, 1.0]))], [], (64, 96))
    p = img.position[img.mask]
    grad = p / [1.0, 4.0, 0.25]
    np.testing.assert_allclose(
        img.normal[img.mask], grad / np.linalg.norm(grad, axis=1, keepdims=True), atol=1e-12
    )


def test_depth_clipping_like_gl():
    far_cut = RefCamera(CAM.position, CAM.target, CAM.up, far=3.9)
    assert not render_reference(far_cut, [sphere()], [FROM_CAMERA], (21, 21)).mask.any()
    far_ok = RefCamera(CAM.position, CAM.target, CAM.up, far=4.1)
    assert render_reference(far_ok, [sphere()], [FROM_CAMERA], (21, 21)).mask[10, 10]
    # The near plane cuts the front cap away: the centre ray sees the inside of the back wall.
    near_cut = RefCamera(CAM.position, CAM.target, CAM.up, near=4.5)
    img = render_reference(near_cut, [sphere()], [FROM_CAMERA], (21, 21))
    np.testing.assert_allclose(img.position[10, 10], [0, 0, -1], atol=1e-12)


def test_nearest_object_wins_and_background_is_kept():
    back = sphere("lambert", matrix=translate(0.0, 0.0, -2.0))
    front = sphere("lambert", matrix=translate(0.6, 0.0, 0.0) @ np.diag([0.5, 0.5, 0.5, 1.0]))
    img = render_reference(CAM, [back, front], [FROM_CAMERA], (41, 41), background=(0.1, 0.2, 0.3, 0.0))
    assert img.object_index[20, 20] == 0 and img.object_index[20, 26] == 1
    q = img.position[20, 26] - [0.6, 0.0, 0.0]
    assert np.linalg.norm(q) == pytest.approx(0.5, abs=1e-12) and q[2] > 0
    assert img.position[20, 20, 2] == pytest.approx(-1.0, abs=1e-12)
    np.testing.assert_allclose(img.rgba[0, 0], [0.1, 0.2, 0.3, 0.0], atol=1e-7)
    assert img.rgba.dtype == np.float32 and img.object_index.dtype == np.int32 and img.mask.dtype == bool
    assert img.rgba.shape == (41, 41, 4) and img.position.dtype == np.float64


def test_unknown_names_are_rejected():
    with pytest.raises(ValueError):
        shade("toon", [0, 0, 0], [0, 1, 0], [0, 1, 0], MAT, [])
    with pytest.raises(ValueError):
        shade("lambert", [0, 0, 0], [0, 1, 0], [0, 1, 0], MAT, [RefLight("area", WHITE)])
    with pytest.raises(ValueError):
        render_reference(CAM, [RefObject("cube", np.eye(4), MAT, "lambert")], [], (4, 4))


def test_a_512_image_of_several_objects_and_lights():
    """(Its speed is measured by the bench, not asserted here: timed tests are noise on a shared machine.)"""
    objects = [
        sphere("phong"),
        sphere("blinn-phong", matrix=translate(1.5, 0.0, -1.0)),
        RefObject("plane", translate(0.0, -1.0, 0.0) @ np.diag([5.0, 1.0, 5.0, 1.0]), MAT, "half-lambert"),
    ]
    lights = [
        FROM_CAMERA,
        RefLight("point", WHITE, position=(2.0, 3.0, 2.0), attenuation=(1.0, 0.1, 0.01)),
        RefLight("spot", WHITE, position=(0.0, 4.0, 0.0)),
    ]
    img = render_reference(CAM, objects, lights, (512, 512))
    assert set(np.unique(img.object_index)) == {-1, 0, 1, 2}
    assert np.isfinite(img.rgba).all()
