"""Random scenes: valid ones render finite values; those of analytic primitives match the exact
reference; random cel ramps match the reference and their own definition.

1. Finite (test_random_valid_scenes_render_finite): random valid scenes render without error and
without NaN or Inf anywhere in the float buffer. Scenes draw on every documented range: 0 to 4
lights of the five types (positions, directions, colours, intensities, attenuations, cones), 1 to 3
objects among sphere, icosphere, cube, plane and torus (translations, rotations, uniform and
non-uniform scales, parents), area lights of any frame and size, shadowed lights (any kernel),
materials (including shininess 0 and up to 1e4), every model,
precision and lighting space, per-object shading, the two cameras; and, more often than chance, the
cases the GLSL guards exist for (a light inside a sphere, in a plane, on a surface, at the eye; a
directional light toward the eye). Small (32x32) so that many programs compile and render in a few
seconds. It asks for finiteness only: an all-black renderer passes it, and the next ones fail it.

2. Against the exact reference (lighthouse/exact/rays.py; section below): spheres, icospheres and
planes, randomly transformed (and parented), under random point (attenuated), directional and spot
(inner/outer, hard-edged too) lights, coloured, of any intensity, with random materials and every
model; per fragment at 0.35 of an 8-bit step RMSE, per vertex and per face at the looser bounds
their O(h) error needs. Tolerances are measured, and stated with what was measured, by the constants.

3. Cel ramps (steps, stops, image strips): against the reference, and against a few lines of NumPy
that evaluate the ramp from its definition, since the reference reads the same baked table as the
renderer (lighthouse/scene/ramps.py) and cannot see a mistake in it.

Reproducible: ``derandomize=True`` (no random seed; the same examples on every run and machine).
"""

from __future__ import annotations

import copy
import hashlib
import math
from pathlib import Path

import numpy as np
import pytest
import yaml
from hypothesis import HealthCheck, assume, example, given, settings
from hypothesis import strategies as st

from lighthouse import maths
from lighthouse.errors import SceneError
from lighthouse.exact.rays import TERMINATOR_EPS, render_reference
from lighthouse.exact.scene import reference_image, reference_inputs
from lighthouse.scene import model, resolve, scene_from_text
from lighthouse.scene.load import build_scene
from lighthouse.scene.ramps import ramp_bands
from lighthouse.scene.shadow_filters import SLOPE_CLAMP
from lighthouse.scene.source import Source
from tests.helpers import STEP, assert_close

CUSTOM = Path(__file__).parents[1] / "render" / "data" / "custom_blinn_phong.glsl"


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
    kind = draw(st.sampled_from(["point", "directional", "spot", "rect", "disk"]))
    out: dict = {"type": kind, "color": draw(COLOR), "intensity": draw(floats(0.0, 3.0))}
    if kind in ("rect", "disk"):  # any frame: a normal, and an up off its line (or the default)
        out["position"] = draw(vec3())
        out["direction"] = draw(DIRECTION)
        up, n = np.array(draw(DIRECTION)), np.array(out["direction"])
        if np.linalg.norm(np.cross(up, n)) <= 1e-3 * np.linalg.norm(up) * np.linalg.norm(n):
            up = np.cross(n, [1.0, 0.0, 0.0] if abs(n[0]) < 0.9 * np.linalg.norm(n) else [0.0, 0.0, 1.0])
        out["up"] = [float(x) for x in up]
        if kind == "rect":
            out["size"] = [draw(floats(0.01, 4.0)), draw(floats(0.01, 4.0))]
        else:
            out["radius"] = draw(floats(0.01, 2.0))
        return out
    if draw(st.booleans()):
        out["shadow"] = draw(st.just(True) | st.builds(lambda k: {"kernel": k}, st.sampled_from([1, 3, 5])))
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
    if out["model"] == "custom":  # a Blinn-Phong of the user's
        out["glsl"] = str(CUSTOM)
    if partial:  # an object's own shading: some keys only, over the scene's
        keep = draw(st.sets(st.sampled_from(sorted(out)), min_size=1))
        if "cel_specular" in keep or "ramp" in keep or "glsl" in keep:
            keep |= {"model"}
        if "model" in keep and "glsl" in out:  # custom needs its file
            keep |= {"glsl"}
        out = {k: v for k, v in out.items() if k in keep}
    return out


def screen_valid(data: dict) -> dict:
    """What screen space refuses made valid (tests/render/test_screen_space.py tests the refusals):
    per-vertex shading where the lighting is in screen space lit per fragment instead, and a
    multisampled frame single-sample where any object is lit in screen space."""
    base = data.setdefault("shading", {})
    places = [base] + [o.setdefault("shading", {}) for o in data["objects"]]
    effective = [base] + [{**base, **o["shading"]} for o in data["objects"]]
    for place, eff in zip(places, effective, strict=True):
        if eff.get("space") == "screen" and eff.get("precision") == "vertex":
            place["precision"] = "fragment"
    if any(eff.get("space") == "screen" for eff in effective):
        data.setdefault("render", {})["samples"] = 1
    for o in data["objects"]:
        if not o["shading"]:
            del o["shading"]
    return data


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
    return screen_valid(data)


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


# --- Against the exact reference ------------------------------------------------------------------
# Random scenes of the primitives the reference knows (sphere, icosphere, plane) under every light
# type and every model, rendered and ray-cast (lighthouse/exact/rays.py) and compared where both
# are defined to agree. An all-black or otherwise wrong renderer fails here; the property above only
# asks for finite values (and covers meshes the reference cannot do).
#
# Left out of the tight comparison, each for a reason the mesh (not the shader) owns, all narrow:
# - the one-pixel ring at the silhouette (tests/helpers.covered) and where the visible object
#   changes: a polygon outline and the exact one cover different pixels;
# - depth ties: where two objects' exact hits lie within DEPTH_TIE along the ray (coincident or
#   crossing surfaces), the mesh's sagitta decides which shows;
# - the pixels within the normal's error (normal_margin: a multiple of the mesh's own sagitta, 0
#   for a plane, plus float32 rounding) of a jump of the shading function (discontinuities: the
#   terminator where a specular term switches off, a ramp's band edge, cel's specular threshold, a
#   hard spot cone). A light in a plane's plane puts the whole plane on such an edge (N.L = 0,
#   I' = 0.5, an edge of every even ramp). There the renderer may pick either side: bounded instead
#   by what the lights there can add (the bound discontinuities() returns), not by the tolerances.
# And the coverage itself is checked: GL and the reference disagree only next to the silhouette.

REF_SIZE = [48, 48]
REF_DETAIL = {  # high: per fragment what is left is the mesh's own O(h^2) error; few, for the caches
    "sphere": st.sampled_from([48, 64, 96]),
    "icosphere": st.sampled_from([4, 5]),
    "plane": st.sampled_from([1, 3, 8]),
}
# Per vertex and per face the error is O(h), and a point light near a surface varies faster than
# any tessellation follows (a per-vertex plane with a light at its centre misses the peak: measured
# 55 steps RMSE): finer meshes, and point and spot lights kept 4 to 6 units from the origin. And
# the models whose shading is smooth in N.L (but for the specular terms' terminator): per vertex
# a ramp's band edge (cel, cel-gooch) smears over a triangle, which the per-fragment property covers.
FLAT_DETAIL = {
    "sphere": st.sampled_from([64, 96, 128]),
    "icosphere": st.sampled_from([5, 6]),
    "plane": st.sampled_from([16, 32]),
}
FLAT_MODELS = ("lambert", "half-lambert", "phong", "blinn-phong", "gooch")
REF_COLOR = st.lists(floats(0.0, 1.0), min_size=3, max_size=3)

# World units: 1.5x the largest sagitta drawn here (icosphere detail 4: 1.1e-3 of its radius) at
# scale 1.2; needed for coincident objects (the same translate and scale, which hypothesis draws).
DEPTH_TIE = 2e-3
# normal_margin: per fragment NORMAL_K x the sagitta; over 1000 examples at NORMAL_K = 1 one pixel
# (of an icosphere at detail 5, a band edge) needed 1.03, the rest 0.
NORMAL_K = 2.0
FLAT_K = 1.0  # per vertex or face: x the facet's angular size h
FLOAT_MARGIN = 1e-6  # float32 rounding of N.L (a light in a plane's plane: N.L = +-1e-7 on GL)
SPOT_STEEP = 1e-3  # a cone whose smoothstep spans less (in cos) than this is as good as a hard edge

# Tolerances, in 8-bit steps, over the compared pixels; measured on this machine (llvmpipe, 48x48)
# over seeded runs of the strategies below besides the derandomized examples (which are milder:
# worst RMSE 0.08 steps per fragment, 1.1 per vertex or face).
# Per fragment, 5300 examples (seeds 1, 2, 3, 7, 11, 21, 31): worst RMSE 0.23 steps, worst pixel 3.9
# steps (a Phong highlight at shininess 128 on a detail-48 sphere), worst share of pixels over one
# step 1.7% (of a 650-pixel object); no pixel over 4 steps.
FRAGMENT_RMSE = 0.35 * STEP
FRAGMENT_FRAC_OVER_STEP = 0.03
FRAGMENT_MAX = 6 * STEP
# Per vertex and per face (FLAT_DETAIL, FLAT_MODELS, far lights), 1500 examples
# (seeds 1 to 5): worst RMSE 5.2 steps, worst pixel 44 steps, worst share over 4 steps 27%, all
# three in one example: Phong per face at shininess 1 on a sphere of detail 96 squashed to
# [0.4, 0.95, 1.13] (a face's normal is off by h x 2.8 there) under two lights of radiance 1.7.
# Loose, as the README's table says per face and per vertex are; still far from what a wrong
# vertex stage or face normal gives (an all-black fragment stage: RMSE 88 steps per fragment).
FLAT_RMSE = 8 * STEP
FLAT_FRAC_OVER_4 = 0.4
FLAT_MAX = 64 * STEP
# A plane seen edge-on is a sliver thinner than a pixel: whether a pixel centre at its very edge is
# covered is decided by the rasterizer's fixed-point snapping of the vertices (measured: one GL
# pixel whose ray meets the plane 0.6% of its size outside its edge, where a 3x3-supersampled ray
# cast finds nothing; 1 such pixel in 7000 examples).
STRAY_PIXELS = 2
MIN_PIXELS = 16  # fewer compared pixels than this prove nothing: the example is drawn again
AREA_TYPES = ("rect", "disk")
SHADOW_EDGE_PIXELS = 2  # tests/render/test_shadows.py: the map decides within 2 pixels of an edge
# ... and within this many of its texels (at the receiver, in world units) of one: the kernel's reach
# (1), the normal offset (1) and their diagonals. An edge can pass between pixel centres, none of them
# lit: found by CI's draws, a plane's edge shadowing a small icosphere all but a sliver 0.003 units
# wide (1.5 texels) left a pixel 9.6 steps lit that every pixel around it said was in shadow.
SHADOW_EDGE_TEXELS = 4
# Past this N.L a shadowed light's slope bias is clamped (shadow_filters.SLOPE_CLAMP: tan = 10) and
# acne may show: measured, a plane lit 85 degrees off its normal speckled up to 10 steps on 7 of
# its 105 pixels. There the map, not the formula, decides.
SHADOW_GRAZING_NL = 1.0 / math.sqrt(1.0 + SLOPE_CLAMP**2)


@st.composite
def ref_light(draw, centres: list, far: bool = False, kinds=("point", "directional", "spot")) -> dict:
    kind = draw(st.sampled_from(kinds))
    out: dict = {"type": kind, "color": draw(REF_COLOR), "intensity": draw(floats(0.05, 2.0))}
    if kind in ("point", "spot"):
        if far:
            t, p = math.radians(draw(floats(0.0, 180.0))), math.radians(draw(floats(0.0, 360.0)))
            r = draw(floats(4.0, 6.0))
            out["position"] = [r * math.sin(t) * math.sin(p), r * math.cos(t), r * math.sin(t) * math.cos(p)]
        else:  # anywhere, and more often than chance at an object's centre (inside a sphere, in a plane)
            out["position"] = draw(st.one_of(vec3(-5.0, 5.0), st.sampled_from(centres).map(list)))
        # c >= 0.25: radiance stays under 4x the light's near it (an unbounded 1/d^2 at a light
        # on a surface magnifies float32 position error without limit; the finiteness test covers it).
        out["attenuation"] = draw(
            st.tuples(floats(0.25, 1.5), floats(0.0, 0.5), floats(0.0, 0.3)).map(list)
            | st.just([1.0, 0.0, 0.0])
        )
        if draw(st.integers(0, 2)) == 0:  # a range (the window to 0), often cutting the light off mid-image
            out["range"] = draw(floats(0.5, 8.0))
    if kind == "directional":
        out["direction"] = draw(DIRECTION)
    if kind == "spot":
        # Aimed near an object, else most cones would miss everything.
        aim = np.array(draw(st.sampled_from(centres))) + np.array(draw(vec3(-0.7, 0.7)))
        d = aim - np.array(out["position"])
        out["direction"] = [float(x) for x in d] if np.linalg.norm(d) > 1e-3 else [0.0, -1.0, 0.0]
        outer = draw(floats(3.0, 80.0))
        out["outer"] = outer
        out["inner"] = draw(st.one_of(floats(0.0, outer), st.just(outer)))  # inner == outer: a hard edge
    return out


@st.composite
def ref_shading(draw, precisions, models) -> dict:
    out: dict = {
        "model": draw(st.sampled_from(models)),
        "precision": draw(st.sampled_from(precisions)),
        "space": draw(st.sampled_from(model.SPACES)),
        "two_sided": draw(st.booleans()),
    }
    if draw(st.booleans()):
        out["blinn_exponent"] = draw(floats(1.0, 8.0))  # b a >= 1 (see shininess below)
    if out["model"] in model.RAMP_MODELS:
        out["ramp"] = {"steps": draw(st.integers(1, 8))}
        out["cel_method"] = draw(st.sampled_from(["ramp", "branches"]))
        if out["model"] == "cel" and draw(st.booleans()):
            out["cel_specular"] = draw(floats(0.05, 0.95))
    if out["model"] in ("gooch", "cel-gooch") and draw(st.booleans()):
        out["gooch"] = {
            "cool": draw(REF_COLOR),
            "warm": draw(REF_COLOR),
            **{k: draw(floats(0.0, 1.0)) for k in ("b", "y", "alpha", "beta")},
            "reserialize": draw(st.booleans()),
        }
    return out


@st.composite
def ref_objects(draw, details: dict, shading=None) -> list:
    objects = []
    for i in range(draw(st.integers(1, 3))):
        mesh = draw(st.sampled_from(sorted(details)))
        obj = {
            "name": f"o{i}",
            "mesh": mesh,
            "detail": draw(details[mesh]),
            "translate": draw(vec3(-1.2, 1.2)),
            "rotate": draw(st.one_of(vec3(-180.0, 180.0), st.just([0.0, 0.0, 0.0]))),
            "scale": draw(st.one_of(floats(0.3, 1.2), st.lists(floats(0.3, 1.2), min_size=3, max_size=3))),
            "material": {
                "color": draw(REF_COLOR),
                "ka": draw(floats(0.0, 0.5)),
                "kd": draw(floats(0.0, 1.0)),
                "ks": draw(floats(0.0, 1.0)),
                # 0 (x^0 = 1) or from 1 up: an exponent in (0, 1) makes x^a non-Lipschitz at the
                # cutoff R.V = 0 (N.H = 0), where a 1e-4 error in the normal is worth 1e-4^a (and
                # below ~1e-38 float32 makes it 0, x^0 = 1, against the reference's 0^a = 0).
                "shininess": draw(st.one_of(st.sampled_from([0.0, 1.0]), floats(1.0, 128.0))),
            },
        }
        if i and draw(st.booleans()):
            obj["parent"] = f"o{draw(st.integers(0, i - 1))}"
        if shading is not None and draw(st.booleans()):  # an object's own shading over the scene's
            obj["shading"] = draw(shading)
        objects.append(obj)
    return objects


@st.composite
def drawn_camera(draw) -> dict:
    """A direction, a field of view and a distance as a multiple of the framed one; place_camera()
    puts it around the framed target (so that nothing meets the near plane)."""
    return {
        "theta": draw(floats(10.0, 170.0)),  # from +Y: never parallel to the up vector
        "phi": draw(floats(0.0, 360.0)),
        "fov": draw(floats(25.0, 70.0)),
        "factor": draw(floats(1.0, 1.8)),
        "orthographic": draw(st.integers(0, 3)) == 0,
    }


@st.composite
def ref_scene_data(draw, precisions=("fragment",), models=model.BUILTIN_MODELS) -> dict:
    flat = precisions != ("fragment",)
    shading = ref_shading(precisions, models)
    objects = draw(ref_objects(FLAT_DETAIL if flat else REF_DETAIL, shading))
    centres = [o["translate"] for o in objects if "parent" not in o]
    data: dict = {
        "objects": objects,
        "shading": draw(shading),
        "render": {"size": REF_SIZE, "background": [0, 0, 0, 0]},
        "camera": draw(drawn_camera()),
    }
    lights = draw(st.one_of(st.none(), st.lists(ref_light(centres, far=flat), min_size=1, max_size=3)))
    if lights is not None:  # else the default light (placed from the view)
        data["lights"] = lights
    return screen_valid(data)


def scene_of(data: dict, where: str, resources):
    """The resolved scene of ``data``, as if read from a file at ``where`` (relative images against
    its folder); without the YAML text, which took most of an example's time."""
    return resolve(build_scene(copy.deepcopy(data), Source(where), Path(where)), resources)


def concrete(data: dict, where: str, resources) -> dict:
    """The drawn scene made a valid one for the comparison: its drawn camera placed at ``factor``
    times the framing distance around the framed target (nothing meets the near plane); and
    object-space lighting under a non-uniform scale, which distorts angles by design (the scene
    warns: tests/stability/test_object_space_scale.py), replaced by world space."""
    drawn = data["camera"]
    framed = scene_of(dict(data, camera={"fov": drawn["fov"]}), where, resources)
    objects = [dict(o) for o in data["objects"]]
    for node in framed.nodes:
        if node.shading.space == "object" and not maths.is_uniform_scale(node.matrix):
            o = objects[node.index]
            o["shading"] = {**o.get("shading", {}), "space": "world"}  # the rest inherited as before
    view = framed.view
    distance = float(np.linalg.norm(view.position - view.target)) * drawn["factor"]
    t, p = math.radians(drawn["theta"]), math.radians(drawn["phi"])
    direction = np.array([math.sin(t) * math.sin(p), math.cos(t), math.sin(t) * math.cos(p)])
    camera = {
        "position": [float(x) for x in view.target + distance * direction],
        "target": [float(x) for x in view.target],
        "fov": drawn["fov"],
    }
    if drawn["orthographic"]:
        camera["projection"] = "orthographic"  # height: framed
    return dict(data, objects=objects, camera=camera)


def object_ring(index: np.ndarray) -> np.ndarray:
    """Pixels next to one showing another object (or none): where the visible object changes, a
    tessellated outline and the exact one pick different objects, as at the silhouette."""
    from scipy.ndimage import grey_dilation, grey_erosion

    return grey_dilation(index, size=3) != grey_erosion(index, size=3)


def depth_ties(camera, objects, size, tol: float) -> np.ndarray:
    """Pixels where two objects' nearest exact hits lie within ``tol`` of each other: coincident or
    crossing surfaces, where which one shows is decided by the mesh's sagitta and depth rounding."""
    if len(objects) < 2:
        return np.zeros(size[::-1], dtype=bool)
    eye = np.asarray(camera.position)
    ts = []
    for obj in objects:
        r = render_reference(camera, [obj], [], size)
        ts.append(np.where(r.mask, np.linalg.norm(np.nan_to_num(r.position) - eye, axis=-1), np.inf))
    t = np.sort(np.stack(ts), axis=0)
    finite = np.isfinite(t[1])  # then t[0] is finite too
    return finite & (np.where(finite, t[1], 0.0) - np.where(finite, t[0], 0.0) < tol)


def outline(camera, objects, scene, k: int = 3) -> np.ndarray:
    """Pixels the exact outline crosses: some but not all of k x k rays across each hit something."""
    w, h = scene.render.size
    hit = render_reference(camera, objects, [], (w * k, h * k)).mask.reshape(h, k, w, k)
    return hit.any(axis=(1, 3)) & ~hit.all(axis=(1, 3))


def _sagitta(node) -> float:
    """1 - the nearest face centroid's distance from the centre of the unit sphere the mesh
    approximates (0 for the plane): how far the mesh's surface strays from the exact one."""
    p, f = node.mesh.positions.astype(np.float64), node.mesh.faces
    if np.ptp(p[:, 1]) == 0:  # the plane (y = 0)
        return 0.0
    return 1.0 - float(np.linalg.norm(p[f].mean(axis=1), axis=1).min())


def position_error(node) -> float:
    """How far (world units) the renderer's surface point may lie from the exact one on this node:
    the sagitta through the node's largest scale, plus float32 rounding."""
    sv = np.linalg.svd(node.matrix[:3, :3], compute_uv=False)
    return _sagitta(node) * float(sv[0]) + 1e-6


# Screen space lights from the geometry buffer (lighthouse/scene/gbuffer_layouts.py), whose normal
# and position carry the layout's precision, not float32's: N.L may stray that far either side of a
# terminator. Found by the shadowed spot draws (seed 24): a light in a plane's plane lit it with
# Phong's specular, up to 62 steps, before each layout's terminator followed its normal's precision
# (tests/render/test_screen_space.py). Bounds of the normal's error (|dN|, so in N.L): half floats
# 2^-11 a component, times 3 for the renormalising; 16-bit unorm octahedral 2/65535 a component,
# times 4 for the fold's stretch.
GBUFFER_NORMAL_ERROR = {"f32": 1e-6, "f16": 2e-3, "f16-depth": 2e-3, "oct16-depth": 2e-4}


def screen_error(scene, node, P: np.ndarray) -> tuple[float, np.ndarray]:
    """(N.L margin, (n,) world units) the geometry buffer adds to a screen-lit node's normal and to
    its points P (0 elsewhere): the position rebuilt from the 24-bit depth buffer (one step of it,
    through the projection's depth curve) or from a stored eye depth, along the view ray, twice."""
    from lighthouse.scene import gbuffer_layouts

    if node.shading.space != "screen":
        return 0.0, np.zeros(len(P))
    lay = gbuffer_layouts.chosen(scene.render.gbuffer, sum(n.shading.space == "screen" for n in scene.nodes))
    v = scene.view
    ahead = maths.normalize(np.asarray(v.target) - np.asarray(v.position))
    z = np.maximum((P - v.position) @ ahead, v.near)
    ortho = v.camera.projection == "orthographic"
    ray = 1.0 if ortho else np.linalg.norm(P - v.position, axis=1) / z  # along the ray per unit depth
    n, f = v.near, v.far
    if lay.depth_buffer:
        dz = (f - n) * 2.0**-24 if ortho else z * z * (f - n) / (f * n) * 2.0**-24
    else:
        dz = z * (2.0**-11 if lay.normal[1] == "f2" else 2.0**-23)
    return GBUFFER_NORMAL_ERROR[lay.name], np.zeros(len(P)) + 2.0 * dz * ray


GRAZING_VIEW = 0.05  # |N.V| below this: within the silhouette's ring, which no oracle compares


def view_directions(scene, P: np.ndarray) -> np.ndarray:
    """(n, 3) unit vectors from the points toward the eye (one direction for an orthographic view)."""
    v = scene.view
    if v.camera.projection == "orthographic":
        return np.broadcast_to(maths.normalize(np.asarray(v.position) - np.asarray(v.target)), P.shape)
    d = np.asarray(v.position) - P
    return d / np.linalg.norm(d, axis=1, keepdims=True)


def normal_margin(node) -> float:
    """How far (in N.L) the renderer's normal may stray from the exact one on this node. The mesh's
    sagitta s (1 - the nearest face centroid's distance from the centre of the unit sphere it
    approximates; 0 for a plane): per fragment the renormalised interpolated normal is off by O(s),
    per vertex or face (an interpolated value, a face's normal) by O(h), the facet's angular size
    h = sqrt(8 s); times the condition number of the node's 3x3 part (the inverse transpose turns
    an angle into at most that much), plus float32 rounding."""
    sagitta = _sagitta(node)
    sv = np.linalg.svd(node.matrix[:3, :3], compute_uv=False)
    error = NORMAL_K * sagitta if node.shading.precision == "fragment" else FLAT_K * math.sqrt(8.0 * sagitta)
    return error * float(sv[0] / sv[-1]) + FLOAT_MARGIN


def _to_lights(scene, P: np.ndarray, N: np.ndarray | None = None):
    """Per light: the unit vector toward it at the exact points P and an upper bound of its radiance
    there (colour x intensity x attenuation x the range's window; a spot's cone is at most 1; an area
    light: the direction of its vector irradiance F and the radiance times |F|, the larger of F cut
    to the horizon of the normals N and uncut, as conventions.md lights every model by it)."""
    from lighthouse.exact import area as reference_area
    from lighthouse.exact.scene import _ref_light

    for li in scene.lights:
        if li.type in AREA_TYPES:
            ref = _ref_light(li)
            F = reference_area.vector_irradiance(P, None, ref)
            f = np.linalg.norm(F, axis=1, keepdims=True)
            if N is not None:
                f = np.maximum(
                    f, np.linalg.norm(reference_area.vector_irradiance(P, N, ref), axis=1, keepdims=True)
                )
            yield li, F / np.maximum(np.linalg.norm(F, axis=1, keepdims=True), 1e-300), li.radiance * f
            continue
        if li.type == "directional":
            yield li, np.broadcast_to(-li.direction, P.shape), np.broadcast_to(li.radiance, P.shape)
            continue
        delta = li.position - P
        d = np.linalg.norm(delta, axis=1, keepdims=True)
        c, lin, q = li.attenuation
        window = 1.0 if li.range is None else np.clip(1 - (d / li.range) ** 4, 0, 1) ** 2
        yield (
            li,
            delta / np.maximum(d, 1e-300),
            li.radiance * window / np.maximum(c + lin * d + q * d * d, 1e-6),
        )


def shadow_edges(scene, ref) -> dict[int, np.ndarray]:
    """Per shadowed light (by index): the (H, W) pixels within SHADOW_EDGE_PIXELS of a change of
    its exact visibility (a shadow's outline, and a closed object's terminator, where it shadows its
    own far side): there the map's texels, its filter and its bias decide, not the formula."""
    from scipy.ndimage import binary_dilation, binary_erosion

    from lighthouse.exact.rays import sees

    _, objects, lights = reference_inputs(scene)
    inverses = [np.linalg.inv(o.matrix) for o in objects]
    P, N = ref.position[ref.mask], ref.normal[ref.mask]
    out = {}
    for j, li in enumerate(lights):
        if not li.shadow:
            continue
        seen = np.ones(ref.mask.shape, dtype=bool)
        seen[ref.mask] = here = sees(objects, inverses, P, N, li)
        k = SHADOW_EDGE_PIXELS
        out[j] = binary_dilation(seen, iterations=k) & ~binary_erosion(seen, iterations=k, border_value=1)
        # Within SHADOW_EDGE_TEXELS texels of the point, where the map looks: out along the normal
        # (the normal offset) and across the light's rays (the kernel), never into the surface.
        radius = SHADOW_EDGE_TEXELS * texel_bound(scene, objects, j, P)
        near = np.zeros(len(P), dtype=bool)
        for u in lookup_directions(li, P, N):
            near |= sees(objects, inverses, P + radius[:, None] * u, N, li) != here
        out[j][ref.mask] |= near
    return out


def lookup_directions(li, P: np.ndarray, N: np.ndarray) -> list[np.ndarray]:
    """(n, 3) unit directions from each point: the normal, eight across the light's rays (their
    part into the surface removed) and those eight turned halfway to the normal."""
    if li.type == "directional":
        L = np.broadcast_to(-np.asarray(li.direction, dtype=float), P.shape)
    else:
        L = np.asarray(li.position, dtype=float) - P
    L = L / np.linalg.norm(L, axis=1, keepdims=True)
    e1 = np.cross(L, np.where(np.abs(L[:, :1]) < 0.9, [[1.0, 0, 0]], [[0, 1.0, 0]]))
    e1 /= np.linalg.norm(e1, axis=1, keepdims=True)
    e2 = np.cross(L, e1)

    def unit(v):
        n = np.linalg.norm(v, axis=1, keepdims=True)
        return np.divide(v, n, out=np.array(N, dtype=float), where=n > 1e-9)

    out = [N]
    for a in np.arange(8) * (math.pi / 4):
        w = math.cos(a) * e1 + math.sin(a) * e2
        w = unit(w - np.minimum(np.sum(w * N, axis=1, keepdims=True), 0.0) * N)
        out += [w, unit(w + N)]
    return out


def texel_bound(scene, objects, j: int, P: np.ndarray) -> np.ndarray:
    """(n,) at least the world size of a texel of light ``j``'s shadow map at the points ``P``, from
    the light and its shadow settings (not from the renderer's fit): a spot's map spans its cone, a
    point light's faces 90 degrees, a directional map at most the scene's bounds."""
    from lighthouse.scene.lights import TABLE
    from lighthouse.scene.shadow_filters import resolution

    li = scene.lights[j]
    res = resolution(li.shadow, TABLE[li.type].shadow.resolution)
    if li.type == "directional":
        cube = np.array([[x, y, z] for x in (-1, 1) for y in (-1, 1) for z in (-1, 1)], dtype=float)
        world = np.concatenate(
            [
                (cube if o.mesh is None else o.mesh.positions) @ o.matrix[:3, :3].T + o.matrix[:3, 3]
                for o in objects
            ]
        )
        return np.full(len(P), np.linalg.norm(world.max(axis=0) - world.min(axis=0)) / res)
    span = 2.0 * (math.tan(math.radians(li.outer)) if li.type == "spot" else 1.0)
    return span * np.linalg.norm(P - np.asarray(li.position), axis=1) / res


def area_specular_directions(li, P: np.ndarray, N: np.ndarray, V: np.ndarray, shading):
    """The unit directions (each (m, 3)) from the points toward where an area light's specular
    method looks: the representative point, or every point of the sampled grid."""
    from lighthouse.exact import area_specular as ras
    from lighthouse.exact.scene import _ref_light

    ref = _ref_light(li)
    if shading.area_method == "sampled":
        points, _ = ras.grid(ref, round(math.sqrt(shading.area_samples)))
        return [ras._unit(q[None, :] - P) for q in points]
    return [ras.representative_direction(P, N, V, ref)]


def discontinuities(scene, ref) -> tuple[np.ndarray, np.ndarray]:
    """(H, W) pixels whose exact shading lies within the normal's margin of a jump of the shading
    function (a shadow's edge among them), and (H, W, 3) a bound of what the renderer may be off by
    there: the sum over lights of what each can add (diffuse, specular, Gooch's two colours)."""
    outlines = shadow_edges(scene, ref)  # (not `edges`: a ramp's band edges are below)
    near_any = np.zeros(ref.mask.shape, dtype=bool)
    bound = np.zeros(ref.mask.shape + (3,))
    eye = scene.view.position
    ortho = scene.view.camera.projection == "orthographic"
    for k, node in enumerate(scene.nodes):
        sel = ref.mask & (ref.object_index == k)
        if not sel.any():
            continue
        sh, mat = node.shading, node.material
        P, N = ref.position[sel], ref.normal[sel]
        gbuffer_nl, gbuffer_pos = screen_error(scene, node, P)
        m0 = normal_margin(node) + gbuffer_nl
        if ortho:
            V = np.broadcast_to(maths.normalize(eye - scene.view.target), P.shape)
        else:
            V = (eye - P) / np.linalg.norm(eye - P, axis=1, keepdims=True)
        e = sh.blinn_exponent * mat.shininess
        albedo = np.asarray(mat.color)
        g = sh.gooch
        most = (
            albedo * max(mat.kd, 1.0) + mat.ks + g.b * np.asarray(g.cool) + g.y * np.asarray(g.warm) + albedo
        )
        near = np.zeros(len(P), dtype=bool)
        # The renderer's points lie within e of the exact ones (along the normal): near a light its
        # direction turns (widening every margin in N.L by what the points either side give) and its
        # radiance may change steeply (a short range's window, 1/d^2): a jump in all but name.
        pos = (position_error(node) + gbuffer_pos)[:, None]
        beside = [list(_to_lights(scene, P + s * pos * N, N)) for s in (-1.0, 1.0)]
        for j, (li, L, radiance) in enumerate(_to_lights(scene, P, N)):
            NL = np.sum(N * L, axis=1)
            (_, L0, r0), (_, L1, r1) = beside[0][j], beside[1][j]
            m = m0 + np.maximum(np.abs(np.sum(N * L0, axis=1) - NL), np.abs(np.sum(N * L1, axis=1) - NL))
            here = (np.abs(r1 - r0) * most).max(axis=1) > STEP
            radiance = np.maximum(np.maximum(radiance, r0), r1)  # the bound: the most either side
            if sh.model in ("phong", "blinn-phong") or (
                sh.model in ("cel", "cel-gooch") and sh.cel_specular is not None
            ):
                here |= np.abs(NL - TERMINATOR_EPS) < m
            if sh.model in model.RAMP_MODELS:
                edges = ramp_bands(node.ramp)[0][1:]
                if len(edges):
                    here |= np.abs((0.5 * NL + 0.5)[:, None] - edges[None, :]).min(axis=1) < m / 2
            if sh.model in ("cel", "cel-gooch") and sh.cel_specular is not None and e > 0:
                H = L + V
                NH = np.sum(N * H, axis=1) / np.maximum(np.linalg.norm(H, axis=1), 1e-300)
                here |= np.abs(NH - sh.cel_specular ** (1.0 / e)) < m
            if li.type == "spot":
                ci, co = math.cos(math.radians(li.inner)), math.cos(math.radians(li.outer))
                if ci - co < SPOT_STEEP:
                    x = -(L @ li.direction)
                    here |= (x > co - m) & (x < ci + m)
            if li.type in AREA_TYPES and sh.model in ("phong", "blinn-phong"):
                # The specular's own directions (the representative point, or each sampled point)
                # switch off at their terminator, not at the vector irradiance's.
                for W in area_specular_directions(li, P, N, V, sh):
                    here |= np.abs(np.sum(N * W, axis=1) - TERMINATOR_EPS) < m
            if j in outlines:  # a shadow's edge, and the grazing band by the terminator (acne's)
                here |= outlines[j][sel] | (np.abs(NL) < m + SHADOW_GRAZING_NL)
            near |= here
            b = bound[sel]
            b[here] += radiance[here] * most
            bound[sel] = b
        near_any[sel] = near
    return near_any, bound


def compare(
    name: str,
    session,
    data: dict,
    rmse: float,
    frac: float,
    pixel_tol: float,
    worst: float,
    where="random.yaml",
):
    """Render ``data`` (a scene file at ``where``) with the session and the reference and check the
    agreement; returns (scene, gl, ref, mask, tight): the pixels both cover less the rings and ties,
    and those of them compared with the tight tolerances (away from jumps), for more checks."""
    from scipy.ndimage import binary_dilation, binary_erosion

    if "factor" in data["camera"]:  # a drawn camera (a kept example may hold a placed one)
        data = concrete(data, where, session.resources)
    scene = scene_of(data, where, session.resources)
    ref = reference_image(scene)
    camera, objects, _ = reference_inputs(scene)
    usable = binary_erosion(ref.mask) & ~object_ring(ref.object_index)
    usable &= ~depth_ties(camera, objects, tuple(scene.render.size), DEPTH_TIE)
    jumps, bound = discontinuities(scene, ref)
    assume((usable & ~jumps).sum() >= MIN_PIXELS)  # decided by the reference alone, never by GL
    gl = session.render(scene)
    mask = usable & (gl[..., 3] > 0)
    tight = mask & ~jumps
    try:
        assert np.isfinite(gl).all(), f"{name}: non-finite values"
        # Coverage: GL and the exact outline differ only next to pixels the exact outline crosses,
        # but for STRAY_PIXELS.
        near = binary_dilation(outline(camera, objects, scene), np.ones((3, 3)))
        stray = ((gl[..., 3] > 0) != ref.mask) & ~near
        assert stray.sum() <= STRAY_PIXELS, (
            f"{name}: {stray.sum()} pixels covered by one side only: {np.argwhere(stray)[:4]}"
        )
        d = assert_close(name, gl, ref.rgba, tight, rmse=rmse, frac=frac, pixel_tol=pixel_tol)
        assert d.max <= worst, f"{name}: {d} (allowed max {worst / STEP:.2f} steps)"
        off = np.abs(gl[..., :3] - ref.rgba[..., :3]) - bound - worst  # and the others' error
        edge = mask & jumps & (off > 0).any(axis=-1)
        assert not edge.any(), f"{name}: {edge.sum()} pixels at a jump off by more than its lights can add"
    except AssertionError as exc:  # with the scene as a file, to run again with lighthouse
        raise AssertionError(
            f"{exc}\nthe scene ({where}):\n{yaml.safe_dump(data, sort_keys=False)}"
        ) from None
    return scene, gl, ref, mask, tight


REF_SETTINGS = settings(
    deadline=None,
    derandomize=True,
    database=None,
    suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large, HealthCheck.filter_too_much],
)


@settings(REF_SETTINGS, max_examples=220)
@given(data=ref_scene_data())
def test_random_scenes_per_fragment_match_the_exact_reference(session, data):
    compare("random-fragment", session, data, FRAGMENT_RMSE, FRAGMENT_FRAC_OVER_STEP, STEP, FRAGMENT_MAX)


@settings(REF_SETTINGS, max_examples=60)
@given(data=ref_scene_data(("vertex", "face"), FLAT_MODELS))
def test_random_scenes_per_vertex_and_face_match_the_exact_reference(session, data):
    compare("random-flat", session, data, FLAT_RMSE, FLAT_FRAC_OVER_4, 4 * STEP, FLAT_MAX)


# --- Random cel ramps: against the reference, and against the ramp's definition ------------------
# The reference reads the baked ramp from lighthouse/scene/ramps.py, the same code as the renderer,
# so a wrong table (band values k/n instead of k/(n - 1), a stop taken from the wrong side, the
# strip's wrong row or no sRGB decoding) would pass every comparison with it. ramp_oracle() below
# evaluates the ramp from its definition (README, lighthouse/scene/model.py's Ramp), on the exact
# geometry of the ray caster, away from band edges.

# Away from band edges, cel per fragment is piecewise constant in I'; the rest is radiance, which a
# normal off by the margin moves by far less than a step. Measured over 900 examples (seeds 1 to 4)
# and the derandomized ones: worst pixel 0.04 steps off the oracle.
ORACLE_MAX = 0.25 * STEP
TABLE_STEP = 1 / 1024  # ramps.RAMP_SIZE: a band starts at the first table entry at or above its edge


def srgb_decode(c: np.ndarray) -> np.ndarray:
    """IEC 61966-2-1's sRGB decoding of values in [0, 1]."""
    return np.where(c <= 0.04045, c / 12.92, ((c + 0.055) / 1.055) ** 2.4)


def ramp_oracle(ramp: dict, strip: np.ndarray | None, i: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The ramp's (len(i), 3) linear value at I' = i and its band edges, from its definition:
    ``steps`` N: N equal bands of I', valued 0, 1/(N-1), ..., 1 (one band: 1); ``stops`` [[x, v],
    ...]: from each x up the value v (the last stop at or below I'; below the first, the first's);
    ``image``: the strip's middle row, sRGB, nearest (W texels over [0, 1])."""
    if "steps" in ramp:
        n = ramp["steps"]
        if n == 1:
            return np.ones((len(i), 3)), np.zeros(0)
        band = np.minimum(np.floor(i * n), n - 1)
        return np.repeat((band / (n - 1))[:, None], 3, axis=1), np.arange(1, n) / n
    if "stops" in ramp:
        xs = np.array([x for x, _ in ramp["stops"]])
        vs = np.array([v for _, v in ramp["stops"]])
        k = np.maximum((xs[None, :] <= i[:, None]).sum(axis=1) - 1, 0)  # xs ascend
        return np.repeat(vs[k][:, None], 3, axis=1), xs[xs > 0]
    row = strip[strip.shape[0] // 2].astype(np.float64) / 255.0
    w = row.shape[0]
    return srgb_decode(row[np.minimum(np.floor(i * w).astype(int), w - 1)]), np.arange(1, w) / w


@st.composite
def ramp_key(draw) -> tuple[dict, np.ndarray | None]:
    kind = draw(st.sampled_from(["steps", "stops", "image"]))
    if kind == "steps":
        return {"steps": draw(st.integers(1, 12))}, None
    if kind == "stops":
        stops = draw(st.lists(st.tuples(floats(0.0, 1.0), floats(0.0, 1.0)), min_size=1, max_size=6))
        return {"stops": [list(x) for x in sorted(stops, key=lambda x: x[0])]}, None
    w, h = draw(st.integers(1, 8)), draw(st.sampled_from([1, 3]))  # the middle row is the ramp
    texels = draw(st.lists(st.integers(0, 255), min_size=3 * w * h, max_size=3 * w * h))
    strip = np.array(texels, dtype=np.uint8).reshape(h, w, 3)
    name = f"strip-{hashlib.sha1(strip.tobytes() + bytes([w, h])).hexdigest()[:12]}.png"
    return {"image": name}, strip


@st.composite
def ramp_scene_data(draw) -> tuple[dict, list, dict]:
    """A cel scene (point and directional lights, no specular band), every object with its own
    drawn ramp; and the ramps and strips by object index."""
    objects = draw(ref_objects(REF_DETAIL))
    ramps, strips = [], {}
    for obj in objects:
        ramp, strip = draw(ramp_key())
        obj["shading"] = {
            "model": "cel",
            "ramp": ramp,
            "cel_method": draw(st.sampled_from(["ramp", "branches"])),
            "space": draw(st.sampled_from(model.SPACES)),
            "two_sided": draw(st.booleans()),
        }
        ramps.append(ramp)
        if strip is not None:
            strips[ramp["image"]] = strip
    centres = [o["translate"] for o in objects if "parent" not in o]
    lights = draw(st.lists(ref_light(centres, kinds=("point", "directional")), min_size=1, max_size=2))
    data = {
        "objects": objects,
        "lights": lights,
        "shading": {"model": "cel", "precision": "fragment"},
        "render": {"size": REF_SIZE, "background": [0, 0, 0, 0]},
        "camera": draw(drawn_camera()),
    }
    return data, ramps, strips


@pytest.fixture(scope="module")
def strip_dir(tmp_path_factory):
    return tmp_path_factory.mktemp("ramps")


# Found by a fresh CI venv's draws: a point light of range 1 on o2's surface, whose mesh points
# lie off the exact sphere's where the window is steep (the oracle and the reference's comparison
# now widen their margins by what the points either side of the exact one give).
LIGHT_ON_SURFACE = Path(__file__).parent / "data" / "ramp_light_on_surface.yaml"
GRAZING_NEAR_LIGHT = Path(__file__).parent / "data" / "ramp_grazing_near_light.yaml"


@settings(REF_SETTINGS, max_examples=100)
@example(drawn=(yaml.safe_load(LIGHT_ON_SURFACE.read_text()), [{"steps": 1}] * 3, {}))
@example(drawn=(yaml.safe_load(GRAZING_NEAR_LIGHT.read_text()), [{"steps": 1}] * 2, {}))
@given(drawn=ramp_scene_data())
def test_random_cel_ramps_match_the_reference_and_their_definition(session, strip_dir, drawn):
    from PIL import Image

    data, ramps, strips = drawn
    for name, strip in strips.items():
        if not (strip_dir / name).exists():
            Image.fromarray(strip).save(strip_dir / name)
    where = str(strip_dir / "ramps.yaml")
    scene, gl, ref, mask, _ = compare(
        "random-ramp", session, data, FRAGMENT_RMSE, FRAGMENT_FRAC_OVER_STEP, STEP, FRAGMENT_MAX, where
    )
    # The oracle: ka albedo + sum over lights of radiance * albedo * ramp(I'), on the ray caster's
    # exact points and normals, where every light's I' is clear of every band edge of the ramp.
    expected = np.zeros(gl.shape[:2] + (3,))
    clear = np.zeros(gl.shape[:2], dtype=bool)
    for k, node in enumerate(scene.nodes):
        sel = mask & (ref.object_index == k)
        if not sel.any():
            continue
        P, N = ref.position[sel], ref.normal[sel]
        albedo, ka = np.asarray(node.material.color), node.material.ka
        gbuffer_nl, gbuffer_pos = screen_error(scene, node, P)
        margin = (normal_margin(node) + gbuffer_nl) / 2 + TABLE_STEP
        value, ok = np.broadcast_to(ka * albedo, P.shape).copy(), np.ones(len(P), dtype=bool)
        # The mesh's points lie within e of the exact ones: a facet's point is on the pixel's ray, so
        # up to e / |N.V| along it (CI's draws: a pixel 0.53 steps off where N.V = 0.31, 0.49 from a
        # light whose range's window is steep there), and the stored position's error is along N.
        # Where a light is near (its window steep, its direction turning fast), that moves the
        # radiance and I' by what the points about give, which the oracle's point cannot know.
        e = (position_error(node) + gbuffer_pos)[:, None]
        V = view_directions(scene, P)
        along = e / np.maximum(np.abs(np.sum(N * V, axis=1, keepdims=True)), GRAZING_VIEW)
        near = [list(_to_lights(scene, P + d)) for d in (e * N, -e * N, along * V, -along * V)]
        for j, (_, L, radiance) in enumerate(_to_lights(scene, P)):  # no spots here: the radiance is exact
            i = np.clip(0.5 * np.sum(N * L, axis=1) + 0.5, 0.0, 1.0)
            ramp, edges = ramp_oracle(ramps[node.index], strips.get(ramps[node.index].get("image")), i)
            value += radiance * albedo * ramp
            moved = [np.clip(0.5 * np.sum(N * k[j][1], axis=1) + 0.5, 0.0, 1.0) for k in near]
            turn = np.max([np.abs(m - i) for m in moved], axis=0)
            spread = np.ptp([k[j][2] for k in near], axis=0)
            ok &= (spread * albedo * ramp).max(axis=1) <= ORACLE_MAX
            if len(edges):
                ok &= np.abs(i[:, None] - edges[None, :]).min(axis=1) > margin + turn
        expected[sel], clear[sel] = value, ok
    assume(clear.sum() >= MIN_PIXELS)
    err = np.abs(gl[..., :3][clear] - expected[clear]).max(axis=1)
    worst = np.argmax(err)
    assert err[worst] <= ORACLE_MAX, (
        f"{err[worst] / STEP:.2f} steps off the ramp's definition at {np.argwhere(clear)[worst].tolist()} "
        f"(GL {gl[..., :3][clear][worst]}, expected {expected[clear][worst]}; ramps {ramps}; "
        f"{(err > ORACLE_MAX).sum()} of {clear.sum()} pixels over)"
    )
