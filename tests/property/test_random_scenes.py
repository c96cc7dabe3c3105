"""Random valid scenes render without error and without NaN or Inf anywhere in the float buffer.

Scenes draw on every documented range: 0 to 4 lights of the three types (positions, directions,
colours, intensities, attenuations, cones), 1 to 3 objects among sphere, icosphere, cube, plane and
torus (translations, rotations, uniform and non-uniform scales, parents), materials (including
shininess 0 and up to 1e4), every model, precision and lighting space, per-object shading, the
two cameras; and, more often than chance, the cases the GLSL guards exist for (a light inside a
sphere, in a plane, on a surface, at the eye; a directional light toward the eye). Small (32x32) so that many programs compile and render in a few seconds.

Reproducible: ``derandomize=True`` (no random seed; the same examples on every run and machine).
"""

from __future__ import annotations

import math

import numpy as np
import pytest
import yaml
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st

from lighthouse.errors import SceneError
from lighthouse.scene import model, resolve, scene_from_text


def floats(lo: float, hi: float):
    return st.floats(lo, hi, allow_nan=False, allow_infinity=False)


def vec3(lo: float = -5.0, hi: float = 5.0):
    return st.lists(floats(lo, hi), min_size=3, max_size=3)


DIRECTION = vec3(-1.0, 1.0).filter(lambda v: math.fsum(x * x for x in v) > 1e-4)
COLOR = st.lists(floats(0.0, 1.5), min_size=3, max_size=3)
ATTENUATION = st.lists(floats(0.0, 2.0), min_size=3, max_size=3).filter(lambda v: any(x > 0 for x in v))
ROUND = st.lists(st.sampled_from([0.0, 0.5, 1.0, -1.0, 2.0]), min_size=3, max_size=3)  # exact in float32
DETAIL = {
    "sphere": st.integers(2, 16),
    "icosphere": st.integers(0, 3),
    "cube": st.integers(1, 4),
    "plane": st.integers(1, 4),
    "torus": st.integers(3, 12),
}


@st.composite
def light(draw) -> dict:
    kind = draw(st.sampled_from(["point", "directional", "spot"]))
    out: dict = {"type": kind, "color": draw(COLOR), "intensity": draw(floats(0.0, 3.0))}
    if kind in ("point", "spot"):
        out["position"] = draw(vec3())
        out["attenuation"] = draw(ATTENUATION)
    if kind in ("directional", "spot"):
        out["direction"] = draw(DIRECTION)
    if kind == "spot":
        outer = draw(floats(0.5, 89.0))
        out["outer"] = outer
        out["inner"] = draw(floats(0.0, outer))
    return out


@st.composite
def shading(draw, partial: bool = False) -> dict:
    out = {
        "model": draw(st.sampled_from(model.MODELS)),
        "precision": draw(st.sampled_from(model.PRECISIONS)),
        "space": draw(st.sampled_from(model.SPACES)),
        "blinn_exponent": draw(floats(0.01, 16.0)),
        "two_sided": draw(st.booleans()),
        "renormalize": draw(st.booleans()),
    }
    if out["model"] in model.RAMP_MODELS:
        out["ramp"] = {"steps": draw(st.integers(1, 8))}
        # Also at the scene's level: inherited by an object of another model it must be ignored
        # (see the regression test below).
        if out["model"] == "cel" and draw(st.booleans()):
            out["cel_specular"] = draw(floats(0.01, 0.99))
    if partial:  # an object's own shading: some keys only, over the scene's
        keep = draw(st.sets(st.sampled_from(sorted(out)), min_size=1))
        if "cel_specular" in keep or "ramp" in keep:
            keep |= {"model"}
        out = {k: v for k, v in out.items() if k in keep}
    return out


@st.composite
def scene_data(draw) -> dict:
    objects = []
    for i in range(draw(st.integers(1, 3))):
        mesh = draw(st.sampled_from(sorted(DETAIL)))
        scale = draw(st.one_of(floats(0.05, 3.0), st.lists(floats(0.05, 3.0), min_size=3, max_size=3)))
        obj = {
            "name": f"o{i}",
            "mesh": mesh,
            "detail": draw(DETAIL[mesh]),
            "translate": draw(st.one_of(vec3(-2.0, 2.0), ROUND)),
            "rotate": draw(st.one_of(vec3(-360.0, 360.0), st.just([0.0, 0.0, 0.0]))),
            "scale": scale,
            "material": {
                "color": draw(COLOR),
                "ka": draw(floats(0.0, 1.0)),
                "kd": draw(floats(0.0, 1.0)),
                "ks": draw(floats(0.0, 1.0)),
                "shininess": draw(st.one_of(st.sampled_from([0.0, 1.0, 32.0]), floats(0.0, 1e4))),
            },
        }
        if i and draw(st.booleans()):
            obj["parent"] = f"o{draw(st.integers(0, i - 1))}"
        if draw(st.booleans()):
            obj["shading"] = draw(shading(partial=True))
        objects.append(obj)
    data: dict = {
        "objects": objects,
        "shading": draw(shading()),
        "render": {"size": [32, 32], "samples": draw(st.sampled_from([1, 4])), "background": [0, 0, 0, 0]},
    }
    lights = draw(st.one_of(st.none(), st.lists(light(), max_size=4)))
    if lights:
        # The cases the guards are for, more often than chance would give them: a light at an
        # object's centre (inside a sphere, in a plane's plane), on a sphere's surface, at the eye.
        specials = [o["translate"] for o in objects]
        specials += [
            [o["translate"][0], o["translate"][1] + o["scale"], o["translate"][2]]
            for o in objects
            if o["mesh"] in ("sphere", "icosphere")
            and "parent" not in o
            and o["rotate"] == [0.0, 0.0, 0.0]
            and not isinstance(o["scale"], list)
        ]  # the sphere's top: a mesh vertex (its pole) when the numbers are round
        for li in lights:
            if "position" in li and draw(st.booleans()):
                li["position"] = list(draw(st.sampled_from(specials)))
    if lights is not None:
        data["lights"] = lights
    if draw(st.booleans()):  # else framed automatically
        theta = draw(floats(5.0, 175.0))  # from +Y: never parallel to the up vector
        phi = draw(floats(0.0, 360.0))
        distance = draw(floats(2.0, 12.0))
        t, p = math.radians(theta), math.radians(phi)
        target = draw(vec3(-0.5, 0.5))
        near = draw(floats(0.01, 0.5))
        camera = {
            "position": [
                target[0] + distance * math.sin(t) * math.sin(p),
                target[1] + distance * math.cos(t),
                target[2] + distance * math.sin(t) * math.cos(p),
            ],
            "target": target,
            "fov": draw(floats(10.0, 120.0)),
            "near": near,
            "far": near * draw(floats(10.0, 1e4)),
        }
        if draw(st.booleans()):
            camera["projection"] = "orthographic"
            camera["height"] = draw(floats(0.5, 10.0))
        for li in data.get("lights") or ():
            if "position" in li and draw(st.integers(0, 4)) == 0:
                li["position"] = list(camera["position"])  # a light at the eye: L = V
            if li["type"] == "directional" and draw(st.integers(0, 2)) == 0:
                # Travelling toward the eye: L = -V (exactly so with an orthographic camera).
                li["direction"] = [p - q for p, q in zip(camera["position"], target, strict=True)]
        data["camera"] = camera
    return data


@settings(
    max_examples=40,
    deadline=None,
    derandomize=True,
    database=None,  # nothing written to .hypothesis/: derandomized runs need no example store
    suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large, HealthCheck.filter_too_much],
)
@given(data=scene_data())
def test_random_valid_scenes_render_finite(session, data):
    text = yaml.safe_dump(data, sort_keys=False)
    scene = resolve(scene_from_text(text, name="random.yaml"), session.resources)
    assume(len(scene.nodes) > 0)
    img = session.render(scene)
    assert img.shape == (32, 32, 4) and img.dtype == np.float32
    bad = ~np.isfinite(img)
    assert not bad.any(), f"{bad.sum()} non-finite values at {np.argwhere(bad)[:5].tolist()} in\n{text}"
    coverage = session.frame.coverage
    assert np.isfinite(coverage).all() and coverage.min() >= 0.0 and coverage.max() <= 1.0


def test_a_scene_cel_specular_does_not_forbid_an_object_of_another_model(session):
    """Found by the property test above. The scene's shading is "any key ... overridden for this
    object" (README), so a cel scene with a highlight band and one Lambert object is valid input.
    Measured in this session before lighthouse/scene/validate.py checked only cel_specular keys
    actually written: SceneError "<scene>:4:27: objects[1].shading.cel_specular: applies to cel
    shading, not lambert", naming a key that is nowhere in the file. Written on the Lambert object
    itself, it is still an error, located at that key."""
    text = """shading: {model: cel, cel_specular: 0.5}
objects:
  - {mesh: sphere}
  - {mesh: cube, translate: [2.5, 0, 0], shading: {model: lambert}}
render: {size: [32, 32]}
"""
    scene = resolve(scene_from_text(text))
    assert np.isfinite(session.render(scene)).all()
    own = text.replace("{model: lambert}", "{model: lambert, cel_specular: 0.5}")
    with pytest.raises(
        SceneError, match=r"^<scene>:4:\d+: objects\[1\]\.shading\.cel_specular: applies to cel"
    ):
        resolve(scene_from_text(own))
