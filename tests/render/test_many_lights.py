"""Thousands of lights (issue #11): the light texture (lighthouse/gpu/lights.py) against one light of
the same total power and against the exact reference, per fragment and per vertex; the texture's
limit as a located validation error; and ranged lights against the reference.

4096 lights at one position with radiance/4096 each sum, in float32, to the one light within a few
ulps (4096 terms of relative error 2^-24 each: about 2e-4 relative at worst), far below one 8-bit
step; the reference sums them in float64.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from lighthouse.exact.scene import reference_image
from lighthouse.scene import resolve, scene_from_text
from tests.helpers import STEP, assert_close, covered, run_cli

MANY = 4096
SCENE = """
camera: {{position: [0.4, 1.6, 3.2], target: [0, 0, 0]}}
lights: [{lights}]
objects:
  - {{mesh: sphere, detail: 48, translate: [0, 0.5, 0], scale: 0.5,
     material: {{color: [0.8, 0.3, 0.2], ks: 0.5, shininess: 24}}}}
  - {{mesh: plane, scale: 2, material: {{color: [0.3, 0.6, 0.9], ks: 0.2, shininess: 8}}}}
shading: {{model: {model}, precision: {precision}}}
render: {{size: [96, 72], background: [0, 0, 0, 0]}}
"""


def _point(position, color, intensity: float, extra: str = "") -> str:
    return (
        f"{{type: point, position: {list(position)}, color: {list(color)}, intensity: {intensity!r}{extra}}}"
    )


def _scene(lights: list[str], model: str = "blinn-phong", precision: str = "fragment"):
    return resolve(scene_from_text(SCENE.format(lights=", ".join(lights), model=model, precision=precision)))


POSITION, COLOR, POWER = (0.8, 1.5, 1.1), (1.0, 0.9, 0.7), 1.6
EXTRA = ", attenuation: [1, 0.2, 0.1], range: 4"


@pytest.mark.parametrize("precision", ["fragment", "vertex"])
def test_4096_lights_equal_one_light_of_the_same_power(session, precision):
    one = _scene([_point(POSITION, COLOR, POWER, EXTRA)], precision=precision)
    many = _scene([_point(POSITION, COLOR, POWER / MANY, EXTRA)] * MANY, precision=precision)
    assert sum(li.type == "point" for li in many.lights) == MANY
    a, b = session.render(one), session.render(many)
    assert np.array_equal(a[..., 3], b[..., 3]) and (a[..., 3] > 0).mean() > 0.3
    lit = a[..., :3].max(axis=-1) > 20 * STEP
    assert lit.mean() > 0.2  # a bright image: the comparison means something
    err = np.abs(a[..., :3] - b[..., :3]).max()
    assert err <= STEP, f"{err / STEP:.3f} steps"
    assert np.abs(a[..., :3] - b[..., :3])[lit].max() <= 1e-3 * a[..., :3][lit].max()


def test_4096_lights_match_the_exact_reference(session, monkeypatch):
    from lighthouse.exact import rays as reference_rays

    scene = _scene([_point(POSITION, COLOR, POWER / MANY, EXTRA)] * MANY)
    gl = session.render(scene)
    runs = []  # (lights, points) of each run the reference shaded
    real = reference_rays._lights

    def counted(lights, P):
        runs.append((len(lights), math.prod(np.shape(P)[:-1])))
        return real(lights, P)

    monkeypatch.setattr(reference_rays, "_lights", counted)
    ref = reference_image(scene)
    # Runs of lights, not one by one (RUN_VALUES in exact/rays.py says what each costs):
    # counted, not timed. Every light shaded in every call, and a run of light x point values near
    # RUN_VALUES on average (measured: 2^14 but for each call's last run; one by one: 546 or 5461).
    assert sum(k for k, _ in runs) % MANY == 0
    values = sum(k * n for k, n in runs) / len(runs)
    assert values >= reference_rays.RUN_VALUES / 2, (values, len(runs))
    mask = covered(gl, ref.mask)
    assert mask.mean() > 0.3
    # measured 0.0176 steps; 3x
    assert_close("many-lights-reference", gl, ref.rgba, mask, rmse=0.053 * STEP, frac=0.01)


def test_each_of_4096_lights_is_its_own(session):
    """Lights at different places and colours, each read from its own texels: a mistake in the
    layout (a record off by one texel, the row wrap at 1024 texels) shows against the reference."""
    rng = np.random.default_rng(11)
    lights = [
        _point(
            (round(float(x), 4), round(float(y), 4), round(float(z), 4)),
            tuple(round(float(c), 4) for c in rng.uniform(0, 1, 3)),
            4.0 / MANY * 8,
            ", range: 1.2",
        )
        for x, y, z in zip(
            rng.uniform(-2, 2, MANY), rng.uniform(0.05, 1.2, MANY), rng.uniform(-2, 2, MANY), strict=True
        )
    ]
    lights.append("{type: directional, direction: [0.3, -1, -0.4], intensity: 0.3}")
    lights.append(
        "{type: spot, position: [0, 2, 0.5], direction: [0, -1, -0.2], inner: 15, outer: 30, range: 3}"
    )
    scene = _scene(lights, model="lambert")
    gl = session.render(scene)
    ref = reference_image(scene)
    # measured 0.0178 steps; 3x
    assert_close("many-distinct", gl, ref.rgba, covered(gl, ref.mask), rmse=0.054 * STEP, frac=0.01)


def test_per_vertex_4096_lights_are_the_sum_of_their_halves(session):
    """Per vertex (the light loop in the vertex shader, reading the texture there) Gouraud differs
    from the exact lighting by construction, so the check is linearity: Lambert's sum over lights,
    interpolated, of all 4096 lights equals the renders of the first and the last 2048 added. The
    last half sits at other texels (and rows) alone than together, so a misread record shows."""
    rng = np.random.default_rng(12)
    pts = np.round(np.c_[rng.uniform(-2, 2, MANY), rng.uniform(0.05, 1.2, MANY), rng.uniform(-2, 2, MANY)], 4)
    cols = np.round(rng.uniform(0, 1, (MANY, 3)), 4)
    lights = [_point(p.tolist(), c.tolist(), 0.01, ", range: 1.5") for p, c in zip(pts, cols, strict=True)]
    both, first, last = (
        session.render(_scene(part, model="lambert", precision="vertex"))[..., :3]
        for part in (lights, lights[: MANY // 2], lights[MANY // 2 :])
    )
    assert both.max() > 30 * STEP and np.abs(first - last).max() > 10 * STEP  # two different halves
    err = np.abs(both - (first + last)).max()
    assert err < 1e-4, err


RANGED = """
camera: {position: [0.3, 2.2, 3.0], target: [0, 0, 0]}
lights:
  - {type: point, position: [-0.6, 0.4, 0.3], color: [1, 0.7, 0.4], intensity: 2, range: 1.1}
  - {type: point, position: [0.9, 0.3, -0.4], attenuation: [1, 0, 1], intensity: 3, range: 0.8}
  - {type: spot, position: [0, 1.5, 0], direction: [0.2, -1, 0.1], inner: 20, outer: 35, range: 2.0}
  - {type: point, position: [0, 3, 3], intensity: 0.3}
objects:
  - {mesh: sphere, detail: 64, translate: [0, 0.45, 0], scale: 0.45,
     material: {color: [0.9, 0.9, 0.9], ks: 0.4, shininess: 16}, shading: {space: SPACE}}
  - {mesh: plane, scale: 2, material: {color: [0.7, 0.7, 0.7], ks: 0.1}, shading: {space: SPACE}}
shading: {model: blinn-phong}
render: {size: [128, 96], background: [0, 0, 0, 0]}
"""


@pytest.mark.parametrize("space", ["world", "eye", "object"])
def test_ranged_lights_match_the_reference_in_every_space(session, space):
    """Object space runs the window on lengths scaled back to world units (the sphere is scaled 0.45)."""
    scene = resolve(scene_from_text(RANGED.replace("SPACE", space)))
    gl = session.render(scene)
    ref = reference_image(scene)
    mask = covered(gl, ref.mask)
    # measured 0.0348 steps (world); 3x
    assert_close(f"ranged-{space}", gl, ref.rgba, mask, rmse=0.11 * STEP, frac=0.002)
    # The ranges cut the image: without them these pixels would be lit by the three near lights.
    unbounded = scene_from_text(
        RANGED.replace("SPACE", space).replace(", range: 1.1", "").replace(", range: 0.8", "")
    )
    far = session.render(resolve(unbounded))
    assert np.abs(far[..., :3] - gl[..., :3])[mask].max() > 20 * STEP


def test_more_texels_than_the_context_holds_is_a_located_error(session, monkeypatch, tmp_path, capsys):
    """The light texture holds WIDTH x GL_MAX_TEXTURE_SIZE texels (5.6 million point lights on
    llvmpipe, more than a scene file's node bound lets one write): past it, exit 2 at ``lights``
    before any program compiles. Here the capacity is lowered to put the limit in reach."""
    from lighthouse.gpu import lights

    ctx = session.frame.ctx
    assert lights.capacity(ctx) == lights.WIDTH * ctx.info["GL_MAX_TEXTURE_SIZE"] >= 1024 * 1024
    path = tmp_path / "crowd.yaml"
    path.write_text(
        SCENE.format(
            lights=", ".join([_point(POSITION, COLOR, 0.01)] * 400), model="lambert", precision="fragment"
        )
    )
    monkeypatch.setattr(lights, "capacity", lambda ctx: 1200)  # 400 point lights need exactly 1200
    assert run_cli("render", str(path), "-o", str(tmp_path / "ok.png")) == 0
    capsys.readouterr()
    monkeypatch.setattr(lights, "capacity", lambda ctx: 1199)
    compiled = session.frame.programs.stats["programs_compiled"]
    assert run_cli("render", str(path), "-o", str(tmp_path / "no.png")) == 2
    err = capsys.readouterr().err
    assert (
        f"{path}:3:9: lights: " in err
        and "lights: 400 lights need 1200 texels" in err
        and "GL_MAX_TEXTURE_SIZE" in err
    )
    assert not (tmp_path / "no.png").exists()
    assert session.frame.programs.stats["programs_compiled"] == compiled
