"""The area-light specular methods (shading.area_method) in GL against NumPy evaluations of the
same definitions (lighthouse/exact/area_specular.py), and the brute-force reference itself
against the small-light limit. Their error against the reference is measured in tests/stability/
and bench/area_lights.py."""

from __future__ import annotations

from types import SimpleNamespace

import numpy as np
import pytest

from bench.scenes import area_lights as al
from lighthouse.exact import area_specular as ras
from lighthouse.exact.scene import reference_image
from lighthouse.scene import resolve, scene_from_text
from lighthouse.shaders.features import program_features
from tests.helpers import STEP, assert_close, covered


def render_and_definition(session, model, method, camera, light, half, a):
    """The render of the floor under ``light`` (specular alone) and the method's NumPy definition
    of it (lighthouse/exact/area_specular.py) on the reference's exact points; and the points'
    (P, N, V, light) for more checks."""
    m, n = al.METHODS[method]
    text = al.SCENE.format(
        camera=camera, light=light, half=half, a=a, r=al.roughness(a), method=m, samples=n, px=64, model=model
    )
    sc = resolve(scene_from_text(text))
    img, ref = session.render(sc), reference_image(sc)
    mask = ref.mask
    P, N = ref.position[mask], ref.normal[mask]
    V = ras._unit(np.asarray(sc.view.position) - P)
    li = sc.lights[0]
    if m == "sampled":
        spec = ras.sampled(model, P, N, V, li, a, 4.0, n)
    else:
        spec = ras.representative(model, P, N, V, li, a, 4.0)
    want = np.zeros(ref.rgba.shape)
    want[mask, :3] = (spec * li.radiance[0])[:, None]
    want[..., 3] = mask
    return img, want, covered(img, mask), (P, N, V, li, spec)


@pytest.mark.parametrize("model", ["phong", "blinn-phong"])
@pytest.mark.parametrize("method", ["representative", "sampled-4", "sampled-16"])
@pytest.mark.parametrize("case", ["near", "grazing"])
def test_each_method_is_its_definition(session, model, method, case):
    camera, light, half, a = al.CASES[case]
    img, want, mask, _ = render_and_definition(session, model, method, camera, light, half, a)
    assert want[..., 0].max() > 0.05
    # measured 0.00033 steps (grazing-representative-phong); the 0.01 floor
    assert_close(f"area-{model}-{method}-{case}", img, want, mask, rmse=0.01 * STEP, frac=0.002)


@pytest.mark.parametrize("model", ["phong", "blinn-phong"])
def test_a_reflection_that_never_meets_the_lights_plane_is_its_definition(session, model):
    """A light stood beside the floor, facing across it: some of the lit floor's reflection rays
    run into the light's plane, the rest away from it, where the representative point is the
    ray's point at the centre's distance pressed onto the plane (the branch the table's cases,
    lights above the floor, never reach)."""
    light = "{type: rect, position: [-1, 0.5, 0], direction: [1, -0.2, 0], up: [0, 1, 0], size: [1.2, 0.8]}"
    # a = 2: a wide lobe, so both branches show
    img, want, mask, (P, N, V, li, spec) = render_and_definition(
        session, model, "representative", "[0.5, 2.5, 3]", light, 2.0, 2.0
    )
    R = 2.0 * np.sum(N * V, axis=1, keepdims=True) * N - V
    front = (P - li.position) @ li.direction > 0
    along = R @ (li.direction / np.linalg.norm(li.direction))
    lit = front & (spec > 1e-3)
    assert (lit & (along < -1e-6)).sum() > 50 and (lit & (along >= -1e-6)).sum() > 50  # both branches
    assert_close(f"area-away-{model}", img, want, mask, rmse=0.01 * STEP, frac=0.002)


@pytest.mark.parametrize("model", ["phong", "blinn-phong"])
@pytest.mark.parametrize("method", ["representative", "sampled-16"])
def test_a_disk_light_is_its_definition(session, model, method):
    """The table's cases are rects; a disk's representative point is clamped into its circle and
    its samples lie on polar cells, each against its NumPy definition."""
    light = "{type: disk, position: [0.2, 0.7, -0.3], direction: [0, -1, 0.4], up: [0, 0, -1], radius: 0.5}"
    img, want, mask, _ = render_and_definition(session, model, method, "[0, 3, 3.5]", light, 2.0, 8.0)
    assert want[..., 0].max() > 0.05
    assert_close(f"area-disk-{model}-{method}", img, want, mask, rmse=0.01 * STEP, frac=0.002)


def test_the_brute_force_specular_of_a_small_light_is_a_point_lights():
    """A 1 cm light 2.5 away: ks L A cos(light) / d^2 times the lobe toward it (the point light's
    specular, conventions.md), within 0.1%; and the grid converges (64 against 128 cells a side)."""
    light = SimpleNamespace(
        type="rect", position=(0.3, 2.5, -0.4), direction=(0.3, -1, 0.5), up=(0, 0, -1), size=(0.01, 0.01)
    )
    rng = np.random.default_rng(3)
    P = np.column_stack([rng.uniform(-1, 1, 50), np.zeros(50), rng.uniform(-1, 1, 50)])
    N = np.tile([0.0, 1.0, 0.0], (50, 1))
    V = ras._unit(np.array([0.6, 2.0, 0.2]) - P)
    d = np.asarray(light.position) - P
    d2 = np.sum(d * d, axis=1)
    n = np.asarray(light.direction) / np.linalg.norm(light.direction)
    W = d / np.sqrt(d2)[:, None]
    point = ras.lobe("phong", N, V, W, 8.0) * 1e-4 * np.maximum(-(W @ n), 0) / d2
    got = ras.exact("phong", P, N, V, light, 8.0, n=64)
    assert point.max() > 1e-6
    np.testing.assert_allclose(got, point, rtol=1e-3, atol=1e-3 * point.max())
    big = SimpleNamespace(**{**vars(light), "size": (1.2, 0.8), "position": (0, 0.6, 0)})
    coarse, fine = (ras.exact("phong", P, N, V, big, 16.0, n=k) for k in (64, 128))
    np.testing.assert_allclose(coarse, fine, atol=2e-3 * fine.max())


def test_area_method_reaches_only_the_phong_family_lit_by_area_lights():
    base = "lights: [{light}]\nobjects: [{{mesh: plane}}]\nshading: {{model: {model}, area_method: sampled, area_samples: 64}}"
    rect = "{type: rect}"

    def defines(model: str, light: str) -> dict:
        sc = resolve(scene_from_text(base.format(light=light, model=model)))
        return program_features(sc, sc.nodes[0]).defines()

    assert defines("phong", rect)["AREA_SAMPLES_SIDE"] == "8" and "AREA_SPECULAR_SAMPLED" in defines(
        "phong", rect
    )
    assert not any(k.startswith("AREA_") for k in defines("lambert", rect))
    assert not any(k.startswith("AREA_") for k in defines("phong", "{type: point}"))
