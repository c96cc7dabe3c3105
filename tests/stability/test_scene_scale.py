"""Huge and tiny scene scales: every coordinate times s (camera position, target, near and far;
light positions; object translations and scales) gives the same image, attenuation [1, 0, 0]
(no distance dependence) and directions unchanged.

Measured on llvmpipe (96x96, a sphere with a child icosphere over a plane, point, spot and
directional lights), the largest difference from the s = 1 image in 8-bit steps, coverage
identical throughout: at most 0.0055 for every power of ten from 1e-8 to 1e8 in six model /
precision / space combinations (the four classic models, every precision and space); at most
0.0046 from 1e-15 to 1e18 in world and eye space, and in object space from 1e-17 to 1e21.
Asserted: 0.01 step at every power of ten in those ranges (in object space, beyond 1e-8 ... 1e8,
only at the limits of the other two).

Where it broke: ``safe_normalize`` (glsl/lib/common.glsl) treats a vector whose squared length
is below 1e-30 (length 1e-15) as zero. In world and eye space the normal was carried by the
inverse transpose, which shrinks it by 1/s: from s ~ 1e15 every normal was "zero" and the scene
lost all direct light (ambient only). The guard (maths.normal_matrix divides by the matrix's own
scale) holds it at 1e16 (asserted below) and on to 1e18. What is left are the vectors to the
point and spot lights, which scale with s in world and eye space: at s = 1e-16 their squared
length is under 1e-30; above s ~ 2e18 it overflows float32 (3.4e38) to inf, first for the pixels
farthest from a light (measured: 1025 pixels differ at 10^18.5, all but 34 at 1e19, all at 1e20);
either way the guard makes them 0 (no light from those lights). Far outside any scene, finite,
and asserted below at 1e-16 and 1e20 as the measured limits; object space moves the lights in with
M^-1, back to ~1, and is immune.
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


CONFIGS = [
    ("blinn-phong", "fragment", "world"),
    ("phong", "vertex", "eye"),
    ("lambert", "face", "object"),
    ("half-lambert", "vertex", "world"),
    ("blinn-phong", "face", "eye"),
    ("phong", "fragment", "object"),
]
TOLERANCE = 0.01  # steps: the same numbers times a power of ten, rounded to float32 (relative
# error ~6e-8), change no pixel by more than a hundredth of a step (measured at most 0.0055)


def _largest_difference(session, config, exponents) -> tuple[float, float]:
    """The largest difference from the s = 1 image over s = 10^e, and the s where it is."""
    base = session.render(scene_at(1.0, *config))
    worst = (0.0, 1.0)
    for e in exponents:
        s = 10.0**e
        img = session.render(scene_at(s, *config))
        assert np.isfinite(img).all(), s
        assert ((img[..., 3] > 0) == (base[..., 3] > 0)).all(), s
        worst = max(worst, (float(difference(img, base).max()), s))
    return worst


@pytest.mark.parametrize("config", CONFIGS)
def test_the_image_does_not_depend_on_the_scene_scale(session, config):
    """Every power of ten from 1e-8 to 1e8."""
    worst, s = _largest_difference(session, config, [e for e in range(-8, 9) if e])
    assert worst < TOLERANCE, (config, worst, s)


@pytest.mark.parametrize("config", CONFIGS)
def test_far_beyond_the_useful_range_it_still_holds(session, config):
    """World and eye space every power of ten from 1e-15 to 1e18 (past that, see the limits
    below); object space also past both limits, at 1e-17, 1e-16 and 1e19 to 1e21."""
    if config[2] == "object":
        exponents = [-17, -16, 19, 20, 21]
    else:
        exponents = [e for e in range(-15, 19) if not -8 <= e <= 8]
    worst, s = _largest_difference(session, config, exponents)
    assert worst < TOLERANCE, (config, worst, s)


def test_at_1e16_the_normals_keep_their_light(session):
    """Measured before the guard: at s = 1e16 (world space) the normal, 1e-16 long after the inverse
    transpose, fell under the zero-length guard: no direct light at all, only ka * albedo. The
    guard: the normal matrix is divided by its own scale (maths.normal_matrix), so normals stay
    near unit length at any scene scale."""
    config = ("blinn-phong", "fragment", "world")
    img = session.render(scene_at(1e16, *config))
    assert np.isfinite(img).all()
    assert difference(img, session.render(scene_at(1.0, *config))).max() < TOLERANCE


@pytest.mark.parametrize("space", ["world", "eye"])
@pytest.mark.parametrize("s", [1e-16, 1e20])
def test_past_the_limits_the_light_vectors_fall_under_the_zero_length_guard(session, s, space):
    """Measured: at s = 1e-16 the vector to each point and spot light is ~1e-16 long (squared:
    under 1e-30), at 1e20 its squared length is past float32's range; both are treated as zero (no
    light from them), and only the directional light (its direction is not scaled) remains. In
    between, at 1e19, 34 pixels still had some of the point and spot light."""
    config = ("lambert", "fragment", space)
    img = session.render(scene_at(s, *config))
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
        scene_from_text(text.format(**values, model="lambert", precision="fragment", space=space))
    )
    assert difference(img, session.render(only_directional)).max() < TOLERANCE
