"""Non-photorealistic shading: cel ramps (both methods), Gooch, cel+Gooch, against the formulas."""

from __future__ import annotations

import numpy as np
import pytest
from PIL import Image

from lighthouse.exact.scene import reference_image
from lighthouse.scene import load_scene, resolve, scene_from_text
from lighthouse.scene.ramps import ramp_bands
from tests.helpers import STEP, assert_close, covered

SCENE = """
camera: {{position: [0, 0, 3.5]}}
lights: [{{type: directional, direction: [-1, -0.3, -0.4]}}]
objects: [{{mesh: sphere, detail: 64, material: {{color: [0.8, 0.3, 0.2], ka: 0.1}}}}]
shading: {{model: {model}, cel_method: {method}{extra}}}
render: {{size: [192, 192], background: [0, 0, 0, 0]}}
"""


def render(session, model, method="ramp", extra=""):
    scene = resolve(scene_from_text(SCENE.format(model=model, method=method, extra=extra)))
    return scene, session.render(scene)


def shades(img) -> np.ndarray:
    return np.unique(img[..., :3][img[..., 3] > 0].reshape(-1, 3), axis=0)


@pytest.mark.parametrize("steps", [2, 3, 4, 8])
def test_cel_steps_give_at_most_n_shades_with_edges_where_the_coefficient_crosses(session, steps):
    scene, img = render(session, "cel", extra=f", ramp: {{steps: {steps}}}")
    assert len(shades(img)) == steps  # the light from the side shows every band, and no more
    ref = reference_image(scene)
    mask = covered(img, ref.mask)
    # Where GL and the exact surface disagree, the exact I' lies at a band edge (the mesh's
    # normal differs from the sphere's by ~1e-4, so only pixels that close to an edge can flip).
    L = -np.array([-1, -0.3, -0.4]) / np.linalg.norm([-1, -0.3, -0.4])
    i_exact = 0.5 * ref.normal @ L + 0.5
    edges = ramp_bands(scene.nodes[0].ramp)[0][1:]
    wrong = mask & (np.abs(img[..., :3] - ref.rgba[..., :3]).max(-1) > STEP)
    distance = np.abs(i_exact[wrong][:, None] - edges[None, :]).min(axis=1)
    assert wrong.sum() < 0.005 * mask.sum() and (distance < 0.01).all(), (wrong.sum(), distance.max())


@pytest.mark.parametrize(
    "ramp", ["{steps: 4}", "{stops: [[0, 0.05], [0.3, 0.4], [0.62, 0.8], [0.9, 1.0]]}", "IMAGE"]
)
@pytest.mark.parametrize("model", ["cel", "cel-gooch"])
def test_ramp_texture_and_branches_give_the_same_image(session, tmp_path, ramp, model):
    if ramp == "IMAGE":
        strip = np.array(
            [[[30, 10, 60], [90, 60, 120], [200, 150, 90], [255, 240, 200], [255, 255, 255]]], np.uint8
        )
        Image.fromarray(strip).save(tmp_path / "warm.png")
        ramp = "{image: warm.png}"
    text = SCENE.format(
        model=model,
        method="ramp",
        extra=f", ramp: {ramp}, cel_specular: 0.9" if model == "cel" else f", ramp: {ramp}",
    )
    (tmp_path / "s.yaml").write_text(text)
    a = session.render(resolve(load_scene(tmp_path / "s.yaml")))
    b = session.render(resolve(load_scene(tmp_path / "s.yaml", ["shading.cel_method=branches"])))
    np.testing.assert_array_equal(a, b)
    assert 4 <= len(shades(a)) <= 6  # banded (plus the specular band)


def test_gooch_moves_lit_side_to_warm_and_unlit_side_to_cool(session):
    scene, img = render(session, "gooch")
    ref = reference_image(scene)
    mask = covered(img, ref.mask)
    # The same formula in NumPy at the exact normals of each pixel (the reference's shade()).
    assert_close("gooch", img, ref.rgba, mask, rmse=0.034 * STEP, frac=0.001)  # measured 0.0111 steps; 3x
    L = -np.array([-1, -0.3, -0.4]) / np.linalg.norm([-1, -0.3, -0.4])
    ndl = ref.normal @ L
    lit, unlit = mask & (ndl > 0.9), mask & (ndl < -0.5)
    assert lit.sum() > 100 and unlit.sum() > 100
    albedo = np.array([0.8, 0.3, 0.2])
    k_warm, k_cool = 0.4 * np.array([1, 1, 0]) + 0.6 * albedo, 0.4 * np.array([0, 0, 1]) + 0.2 * albedo
    t = lambda n: 0.5 * (0.5 * n + 0.5) + 0.25  # noqa: E731 - the lecture's re-serialized blend
    np.testing.assert_allclose(
        img[lit][:, :3], (1 - t(ndl[lit]))[:, None] * k_cool + t(ndl[lit])[:, None] * k_warm, atol=2e-4
    )
    warm, cool = img[lit][:, :3].mean(0), img[unlit][:, :3].mean(0)
    # Toward warm where lit, toward cool where not (the re-serialized t stays in [0.25, 0.75]).
    assert np.linalg.norm(warm - k_warm) < np.linalg.norm(cool - k_warm)
    assert np.linalg.norm(cool - k_cool) < np.linalg.norm(warm - k_cool)
    assert cool[2] / cool[0] > 2 * warm[2] / warm[0]  # measured 2.6x


def test_cel_gooch_quantises_the_gooch_blend(session):
    scene, img = render(session, "cel-gooch", extra=", ramp: {steps: 3}")
    assert len(shades(img)) == 3
    ref = reference_image(scene)
    # measured 0.29 steps (pixels at a band's edge); 3x
    assert_close("cel-gooch", img, ref.rgba, covered(img, ref.mask), rmse=0.87 * STEP, frac=0.005)
