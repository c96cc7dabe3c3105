"""Huge and tiny scene scales: every coordinate times s (camera position, target, near and far;
light positions; object translations and scales) gives the same image, attenuation [1, 0, 0]
(no distance dependence) and directions unchanged.

Measured on llvmpipe (96x96, a sphere with a child icosphere over a plane, point, spot and
directional lights), the largest difference from the s = 1 image in 8-bit steps: at most 0.01
for every s from 1e-8 to 1e8 in four model / precision / space combinations, and for every s
from 1e-15 to 1e14 with Blinn-Phong per fragment in world space; coverage identical.

Where it broke: ``safe_normalize`` (glsl/lib/common.glsl) treats a vector whose squared length
is below 1e-30 (length 1e-15) as zero. In world and eye space the normal was carried by the
inverse transpose, which shrinks it by 1/s: from s ~ 1e15 every normal was "zero" and the scene
lost all direct light (ambient only). The guard (maths.normal_matrix divides by the matrix's own
scale) holds it at 1e16, asserted below. Below s ~ 1e-15 the vectors to the lights are still
"zero": far outside any scene, finite, and asserted below as the measured limit.
"""

from __future__ import annotations

import numpy as np
import pytest

from lighthouse.metrics import difference
from lighthouse.scene import resolve, scene_from_text


def _num(x: float) -> str:
    # Thirteen significant digits with a dot and an exponent: a number to YAML 1.1 and 1.2 alike.
    return f"{x:.12e}"


def _vec(v, s: float) -> str:
    return "[" + ", ".join(_num(a * s) for a in v) + "]"


TEMPLATE = """
camera: {{position: {cam}, target: {target}, fov: 40, near: {near}, far: {far}}}
lights:
  - {{type: point, position: {l1}}}
  - {{type: spot, position: {l2}, direction: [-1, -1, -1], inner: 20, outer: 30, intensity: 0.5}}
  - {{type: directional, direction: [1, -0.5, -1], intensity: 0.3}}
objects:
  - {{name: a, mesh: sphere, detail: 32, translate: {t1}, scale: {s1}, material: {{color: [0.8, 0.3, 0.2]}}}}
  - {{name: b, mesh: plane, translate: {t2}, scale: {s2}, material: {{color: [0.2, 0.6, 0.3]}}}}
  - {{name: c, mesh: icosphere, detail: 3, parent: a, translate: [1.3, 0.6, 0.4], scale: 0.3}}
shading: {{model: {model}, precision: {precision}, space: {space}}}
render: {{size: [96, 96], background: [0, 0, 0, 0]}}
"""


def scene_at(s: float, model: str, precision: str, space: str):
    # The child's translate and scale are relative to its parent, which carries the factor s.
    text = TEMPLATE.format(
        cam=_vec((1, 2, 5), s),
        target=_vec((0, 0, 0), s),
        near=_num(0.1 * s),
        far=_num(100 * s),
        l1=_vec((2, 3, 3), s),
        l2=_vec((2, 2, 2), s),
        t1=_vec((0, 0.2, 0), s),
        s1=_num(s),
        t2=_vec((0, -1, 0), s),
        s2=_num(3 * s),
        model=model,
        precision=precision,
        space=space,
    )
    return resolve(scene_from_text(text))


CONFIGS = [("blinn-phong", "fragment", "world"), ("phong", "vertex", "eye"), ("lambert", "face", "object")]


@pytest.fixture(scope="module")
def baseline(session):
    return {c: session.render(scene_at(1.0, *c)) for c in CONFIGS}


@pytest.mark.parametrize("s", [1e-3, 1e-2, 1e-1, 10.0, 1e2, 1e3, 1e4])
@pytest.mark.parametrize("config", CONFIGS)
def test_the_image_does_not_depend_on_the_scene_scale(session, baseline, config, s):
    """Tolerance 0.1 step: the same numbers times a power of ten, rounded to float32 (relative
    error ~6e-8), change no pixel by more than a hundredth of a step (measured 0.01)."""
    base = baseline[config]
    img = session.render(scene_at(s, *config))
    assert np.isfinite(img).all()
    assert ((img[..., 3] > 0) == (base[..., 3] > 0)).all()
    assert difference(img, base).max() < 0.1


@pytest.mark.parametrize("s", [1e-14, 1e14])
def test_far_beyond_the_useful_range_it_still_holds(session, baseline, s):
    config = CONFIGS[0]
    img = session.render(scene_at(s, *config))
    assert difference(img, baseline[config]).max() < 0.1  # measured 0.00


def test_at_1e16_the_normals_keep_their_light(session, baseline):
    """Measured before the guard: at s = 1e16 (world space) the normal, 1e-16 long after the inverse
    transpose, fell under the zero-length guard: no direct light at all, only ka * albedo. The
    guard: the normal matrix is divided by its own scale (maths.normal_matrix), so normals stay
    near unit length at any scene scale."""
    config = ("blinn-phong", "fragment", "world")
    img = session.render(scene_at(1e16, *config))
    assert np.isfinite(img).all()
    assert difference(img, baseline[config]).max() < 0.1


def test_below_1e_17_the_light_vectors_fall_under_the_zero_length_guard(session):
    """Measured: at s = 1e-17 (world space) the vector to each point and spot light is ~1e-17
    long and treated as zero (no light from them); only the directional light (its direction is
    not scaled) remains. Object space is immune: it moves the lights in with M^-1, back to ~1."""
    config = ("lambert", "fragment", "world")
    img = session.render(scene_at(1e-17, *config))
    assert np.isfinite(img).all()
    assert difference(img, session.render(scene_at(1.0, *config))).max() > 10
    # What is left is exactly the directional light alone, at s = 1.
    text = TEMPLATE.replace("  - {{type: point, position: {l1}}}\n", "").replace(
        "  - {{type: spot, position: {l2}, direction: [-1, -1, -1], inner: 20, outer: 30, intensity: 0.5}}\n",
        "",
    )
    assert text.count("type:") == 1
    values = dict(
        cam=_vec((1, 2, 5), 1),
        target=_vec((0, 0, 0), 1),
        near=_num(0.1),
        far=_num(100),
        t1=_vec((0, 0.2, 0), 1),
        s1=_num(1),
        t2=_vec((0, -1, 0), 1),
        s2=_num(3),
    )
    only_directional = resolve(
        scene_from_text(text.format(**values, model="lambert", precision="fragment", space="world"))
    )
    assert difference(img, session.render(only_directional)).max() < 0.1
