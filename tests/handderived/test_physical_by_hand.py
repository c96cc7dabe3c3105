"""The physical model (glTF 2.0's metallic-roughness BRDF) at points worked by hand, in the
renderer and in the reference alike.

Head-on (N = V = L, so H = N, N.H = V.H = 1): F = F0, D = 1 / (pi alpha^2), Vis = 1/4 (both square
roots are 1), so f N.L = (1 - F0) c_diff / pi + F0 / (4 pi alpha^2). At roughness 0.5, alpha^2 =
0.0625 and 1 / (4 pi alpha^2) = 1.2732395:
- a grey dielectric, colour 0.8: 0.96 * 0.8 / pi + 0.04 * 1.2732395 = 0.2444620 + 0.0509296, plus
  the ambient k_a c_diff = 0.1 * 0.8 = 0.08: 0.3753916;
- a metal, colour (0.8, 0.6, 0.4): c_diff = 0, F0 = the colour: (1.0185916, 0.7639437, 0.5092958),
  and no ambient.
At 60 degrees (N.L = N.V = 1/2, L and V on either side of N in one plane: H = N, V.H = 1/2): F =
F0 + (1 - F0) / 32, D as head-on, Vis = 1/2 / (2 * 1/2 * sqrt(1/4 (1 - alpha^2) + alpha^2)) =
1/2 / sqrt(0.25 + 0.75 alpha^2), so the metal's specular times N.L is F D Vis / 2.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from lighthouse.exact.rays import RefLight, RefMaterial, shade
from lighthouse.scene import resolve, scene_from_text

GREY = 0.3753916
METAL = (1.0185916, 0.7639437, 0.5092958)


def plane(colour, metallic: float) -> str:
    return f"""
camera: {{position: [0, 0, 4], target: [0, 0, 0], projection: orthographic, height: 1}}
lights: [{{type: directional, direction: [0, 0, -1]}}]
objects: [{{mesh: plane, rotate: [90, 0, 0], scale: 4, material: {{color: {list(colour)}, metallic: {metallic}, roughness: 0.5}}}}]
shading: {{model: physical}}
render: {{size: [8, 8]}}
"""


@pytest.mark.parametrize(
    ("colour", "metallic", "expected"), [((0.8,) * 3, 0, (GREY,) * 3), ((0.8, 0.6, 0.4), 1, METAL)]
)
def test_head_on_in_the_renderer(session, colour, metallic, expected):
    image = session.render(resolve(scene_from_text(plane(colour, metallic))))
    # measured: within 2e-7 of the hand values (float32); asserted 1e-5
    np.testing.assert_allclose(image[..., :3].reshape(-1, 3), [expected] * 64, atol=1e-5)


def test_head_on_and_at_sixty_degrees_in_the_reference():
    N = np.array([0.0, 0.0, 1.0])
    grey = RefMaterial((0.8,) * 3, 0.1, 0.7, 0.5, 32.0, metallic=0.0, roughness=0.5)
    head_on = RefLight("directional", (1.0, 1.0, 1.0), direction=(0.0, 0.0, -1.0))
    np.testing.assert_allclose(shade("physical", [0, 0, 0], N, N, grey, [head_on]), [GREY] * 3, rtol=1e-7)
    metal = RefMaterial((0.8, 0.6, 0.4), 0.1, 0.7, 0.5, 32.0, metallic=1.0, roughness=0.5)
    np.testing.assert_allclose(shade("physical", [0, 0, 0], N, N, metal, [head_on]), METAL, rtol=1e-7)
    s = math.sin(math.radians(60))
    L, V = np.array([s, 0, 0.5]), np.array([-s, 0, 0.5])
    a2 = 0.0625
    D, vis = 1 / (math.pi * a2), 0.5 / math.sqrt(0.25 + 0.75 * a2)
    at_sixty = RefLight("directional", (1.0, 1.0, 1.0), direction=tuple(-L))
    f0 = np.array([0.8, 0.6, 0.4])
    expected = (f0 + (1 - f0) / 32) * D * vis * 0.5
    np.testing.assert_allclose(shade("physical", [0, 0, 0], N, V, metal, [at_sixty]), expected, rtol=1e-7)


def test_the_reference_and_the_renderer_clamp_alpha_alike():
    """alpha = roughness^2 at least 0.001 on both sides (a delta lobe no pixel samples below): the
    reference keeps its own copy (it imports nothing of the renderer's), the GLSL its literal."""
    from pathlib import Path

    from lighthouse.exact import physical
    from lighthouse.scene import shading_models

    glsl = (Path(shading_models.__file__).parents[2] / "glsl" / "lib" / "physical.glsl").read_text()
    assert physical.ALPHA_MIN == shading_models.ALPHA_MIN == 1e-3
    assert "PHYSICAL_ALPHA_MIN = 1e-3;" in glsl
