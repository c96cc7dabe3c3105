"""Post-processing outlines against established implementations: the GPU Sobel pass equals
SciPy's Sobel of the same geometry buffer, and the GPU Canny agrees with scikit-image's."""

from __future__ import annotations

import numpy as np
import pytest
from scipy import ndimage
from skimage.feature import canny

from lighthouse.scene import resolve, scene_from_text

SCENE = """
camera: {position: [0.4, 1.6, 7], target: [0, 0, 0], fov: 35}
lights: [{type: point, position: [-3, 4, 6]}, {type: directional, direction: [1, -1, -1], intensity: 0.4}]
objects:
  - {mesh: sphere, translate: [-1.7, 0, 0], material: {color: [0.9, 0.4, 0.2]}}
  - {mesh: cube, scale: 0.7, rotate: [20, 30, 0], material: {color: [0.2, 0.6, 0.9]}}
  - {mesh: torus, scale: 0.7, rotate: [60, 0, 0], translate: [1.8, 0, 0], material: {color: [0.3, 0.8, 0.3]}}
  - {mesh: plane, scale: 6, translate: [0, -1.1, 0], material: {color: [0.8, 0.8, 0.8]}}
shading: {model: blinn-phong}
render: {size: [320, 200]}
"""


def render(session, outline: str, keep: set[str], text: str = SCENE):
    scene = resolve(scene_from_text(text + f"outline: {outline}\n"))
    frame = session.frame
    frame.named["post"].keep, frame.named["post"].kept = keep, {}
    try:
        img = frame.render(scene)
    finally:
        frame.named["post"].keep = set()
    return img, frame.named["post"].kept


def test_gpu_sobel_equals_scipy_sobel_of_the_same_buffers(session):
    _, kept = render(session, "{method: sobel}", {"gbuffer", "sobel"})
    g, gpu = kept["gbuffer"].astype(np.float64), kept["sobel"]

    def magnitude(channels):
        sx = [ndimage.sobel(g[..., c], axis=1, mode="nearest") for c in channels]
        sy = [ndimage.sobel(g[..., c], axis=0, mode="nearest") for c in channels]
        return np.sqrt(sum(a**2 for a in sx) + sum(b**2 for b in sy))

    depth, normal = magnitude([3]), magnitude([0, 1, 2])
    # float32 on the GPU against float64 here: relative tolerance at the scale of the buffers.
    np.testing.assert_allclose(gpu[..., 0], depth, rtol=1e-4, atol=1e-4 * depth.max())
    np.testing.assert_allclose(gpu[..., 1], normal, rtol=1e-4, atol=1e-5)
    assert normal.max() > 1 and gpu[..., 2].sum() > 200  # there are edges, and they were found


def test_a_plane_at_a_grazing_angle_is_not_an_edge_but_a_depth_step_is(session):
    text = """
camera: {position: [0, 0.25, 6], target: [0, 0, -4], fov: 40}
lights: [{type: directional, direction: [0, -1, -0.2]}]
objects:
  - {mesh: plane, scale: 20, translate: [0, -0.1, -10]}
  - {mesh: plane, scale: 0.6, rotate: [90, 0, 0], translate: [0, 0.2, -2]}
  - {mesh: plane, scale: 0.6, rotate: [90, 0, 0], translate: [0.4, 0.3, -1.2]}
render: {size: [256, 160]}
"""
    _, kept = render(session, "{method: sobel}", {"gbuffer", "sobel"}, text)
    g, edges = kept["gbuffer"], kept["sobel"][..., 2] > 0
    floor = (np.abs(g[..., 1] - 1) < 1e-3) & (g[..., 3] < 90)  # normal +Y, not background
    inner = ndimage.binary_erosion(floor, iterations=3)
    assert inner.sum() > 3000 and edges[inner].sum() == 0
    # The two facing squares overlap with the same normal: only depth tells them apart.
    facing = np.abs(g[..., 2] - 1) < 1e-3
    d = np.where(facing, g[..., 3], 0)
    step = facing & ndimage.binary_dilation(facing & (d > 7.6)) & ndimage.binary_dilation(facing & (d < 7.6))
    assert step.sum() > 10 and edges[step].mean() > 0.9


@pytest.mark.parametrize("source", ["luminance", "depth"])
def test_gpu_canny_agrees_with_scikit_image(session, source):
    sigma, low, high = 1.5, 0.08, 0.2
    if source == "depth":
        low, high = 0.5, 1.5
    outline = f"{{method: canny, source: {source}, sigma: {sigma}, low: {low}, high: {high}}}"
    _, kept = render(session, outline, {"canny_source", "canny"})
    image = kept["canny_source"][..., 0].astype(np.float64)
    ours = kept["canny"][..., 0] == 1.0
    theirs = canny(image, sigma=sigma, low_threshold=low, high_threshold=high)
    margin = int(4 * sigma + 0.5) + 2  # the two smooth the border differently
    inner = np.zeros_like(ours)
    inner[margin:-margin, margin:-margin] = True
    ours, theirs = ours & inner, theirs & inner
    assert theirs.sum() > 300
    # Pixel for pixel: the suppression interpolates the magnitudes across the edge as scikit-image
    # does (float32 against float64 may flip a near tie). The 45-degree quantised suppression it
    # replaced (issue #9) moved ridges by a pixel and agreed on 85% (luminance) and 90% (depth).
    mismatched = (ours != theirs).sum()
    assert mismatched <= 0.005 * theirs.sum(), (mismatched, theirs.sum())


def test_hysteresis_stops_when_stable(session):
    render(session, "{method: canny, iterations: 4096}", set())
    n = session.frame.named["post"].iterations
    assert 4 <= n < 400  # stopped by the occlusion query, far below the bound
    assert session.frame.passes_run == ["forward", "canny"]
