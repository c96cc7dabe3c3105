"""The depth resolution the clip-plane warning quotes (resolve.view_depth_resolution), worked out
from the window depth: w(z) = (1/n - 1/z) / (1/n - 1/f), so dw/dz = 1 / (z^2 (1/n - 1/f)), and one
step of a 24-bit buffer (dw = 2^-24) at the target distance z is dz = z^2 (1/n - 1/f) 2^-24."""

from __future__ import annotations

import pytest

from lighthouse.scene import resolve, scene_from_text
from lighthouse.scene.resolve import view_depth_resolution


@pytest.mark.parametrize(("near", "far", "z"), [(0.1, 100.0, 5.0), (0.001, 0.01, 3.0), (2.0, 1e6, 400.0)])
def test_one_step_of_the_depth_buffer_at_the_target(near, far, z):
    text = f"camera: {{position: [0, 0, {z}], target: [0, 0, 0], near: {near}, far: {far}}}\nobjects: [{{mesh: sphere}}]\n"
    view = resolve(scene_from_text(text)).view
    assert view_depth_resolution(view) == pytest.approx(z * z * (1 / near - 1 / far) / 2**24, rel=1e-12)
