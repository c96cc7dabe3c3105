"""Random scenes lit by everything the renderer draws, against the exact reference: rect and disk
lights (every specular method), shadowed directional, point and spot lights, ranged and unranged
point and spot lights mixed in one frame, in every lighting space (screen space's per-tile light
lists included) and every precision. The comparison is test_random_scenes.compare: the same
exclusions (silhouette rings, depth ties, jumps of the shading function, each bounded by what its
lights can add), with a shadow's edge one more jump (shadow_edges there).

The bounds are per configuration, each 3x the worst measured (the constants say over what):
- per fragment, unshadowed: area lights add their own jumps to the oracle's (the specular's
  representative or sampled points switch off at their own terminator), and otherwise agree to
  a fraction of a step (the diffuse is the same closed form on both sides, the specular the same
  method);
- per fragment, shadowed: exact away from a shadow's edge and from the grazing band where the
  slope bias is clamped and acne may show, both bounded by what the light can add there;
- per vertex and per face: unshadowed (a vertex's visibility is interpolated across its
  triangles, so the edge follows the mesh: tests/render/test_shadows.py measures that).

Found by these draws: a plane's side facing away from a shadowed light came out lit 1 degree past
the terminator (Gooch shows that side); now in its own shadow on both sides (docs/conventions.md).
And two gaps in the oracle: a shadow's edge passing between pixel centres (a sliver of lit surface
thinner than a pixel: now found within the map's texels, in world units), and screen space's
geometry buffer, whose precision moves N.L (test_random_scenes.GBUFFER_NORMAL_ERROR). And one in
the renderer: a light in a plane's plane lit it with a speckled specular in screen space, the
stored normal's error across the terminator (each layout's terminator now its normal's precision:
tests/render/test_screen_space.py).
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import yaml
from hypothesis import example, given, settings
from hypothesis import strategies as st

from lighthouse.scene import model
from lighthouse.scene.lights import TABLE as LIGHT_TYPES
from tests.helpers import STEP
from tests.property.test_random_scenes import (
    FLAT_DETAIL,
    FLAT_MAX,
    FLAT_MODELS,
    REF_COLOR,
    REF_DETAIL,
    REF_SETTINGS,
    REF_SIZE,
    compare,
    drawn_camera,
    floats,
    ref_light,
    ref_objects,
    ref_shading,
    screen_valid,
    vec3,
)

# Each bound 3x the worst measured over seeded runs of these strategies (seeds 1, 2, 3; llvmpipe,
# 48x48), away from the jumps the oracle bounds separately.
# Unshadowed per fragment, area lights among point, spot and directional ones (273 examples):
# worst RMSE 0.129 steps, worst pixel 1.32 steps, worst share over one step 0.52%.
LIGHTS_RMSE = 0.38 * STEP
LIGHTS_FRAC_OVER_STEP = 0.015
LIGHTS_MAX = 3.9 * STEP
# Shadowed per fragment, off the shadows' edges (test_random_scenes.shadow_edges: within two pixels
# of a change of visibility, or within four of the map's texels of one) and the grazing band where
# the slope bias is clamped (SHADOW_GRAZING_NL): over 761 examples (these strategies at seeds 1 to
# 3, and 400 with a shadowed spot aimed at an object, seeds 21 to 24) worst RMSE 0.114 steps, worst
# pixel 2.58 steps and worst share over one step 0.44%, all three in one example whose worst pixel
# is a Phong highlight's, the same unshadowed; the two scenes CI's fresh venv found (kept below) 0.
SHADOW_RMSE = 0.34 * STEP
SHADOW_FRAC_OVER_STEP = 0.013
SHADOW_MAX = 7.7 * STEP
# Per vertex and per face under area lights among the rest (180 examples): worst RMSE 1.21 steps,
# worst share over four steps 8.3%, worst pixel 42 steps (FLAT_MAX, 64, is kept: 3x would loosen it).
LIGHTS_FLAT_RMSE = 3.6 * STEP
LIGHTS_FLAT_FRAC_OVER_4 = 0.25


@st.composite
def area_light(draw, centres: list) -> dict:
    """A rect or a disk 1 to 4 units from an object's centre, facing it (else it lights nothing)."""
    kind = draw(st.sampled_from(["rect", "disk"]))
    aim = np.array(draw(st.sampled_from(centres)), dtype=float)
    t, p = math.radians(draw(floats(0.0, 180.0))), math.radians(draw(floats(0.0, 360.0)))
    r = draw(floats(1.0, 4.0))
    offset = r * np.array([math.sin(t) * math.sin(p), math.cos(t), math.sin(t) * math.cos(p)])
    facing = -offset + np.array(draw(vec3(-0.5, 0.5)))
    up = np.array(draw(vec3(-1.0, 1.0)))
    f = facing / np.linalg.norm(facing)
    if np.linalg.norm(np.cross(up, f)) <= 0.1 * np.linalg.norm(up) + 1e-9:  # parallel, or zero
        up = np.cross(f, [1.0, 0.0, 0.0] if abs(f[0]) < 0.9 else [0.0, 0.0, 1.0])
    out: dict = {
        "type": kind,
        "color": draw(REF_COLOR),
        "intensity": draw(floats(0.05, 2.0)),
        "position": [float(x) for x in aim + offset],
        "direction": [float(x) for x in facing],
        "up": [float(x) for x in up],
    }
    if kind == "rect":
        out["size"] = [draw(floats(0.1, 2.0)), draw(floats(0.1, 2.0))]
    else:
        out["radius"] = draw(floats(0.05, 1.0))
    return out


@st.composite
def any_light(draw, centres: list, far: bool, shadows: bool) -> dict:
    if draw(st.integers(0, 2)) == 0:
        return draw(area_light(centres))
    li = draw(ref_light(centres, far=far))
    if shadows and LIGHT_TYPES[li["type"]].shadow is not None and draw(st.booleans()):
        li["shadow"] = True
    return li


@st.composite
def lit_scene_data(draw, precisions=("fragment",), models=model.BUILTIN_MODELS, shadows: bool = True) -> dict:
    """Objects as test_random_scenes draws them, under 1 to 4 lights of every type, at least one of
    them an area light or a shadowed one; the Phong family's area method drawn too."""
    flat = precisions != ("fragment",)
    shading = ref_shading(precisions, models)
    objects = draw(ref_objects(FLAT_DETAIL if flat else REF_DETAIL, shading))
    centres = [o["translate"] for o in objects if "parent" not in o]
    lights = draw(st.lists(any_light(centres, flat, shadows), min_size=1, max_size=4))
    if not any(li["type"] in ("rect", "disk") or li.get("shadow") for li in lights):
        lights[0] = draw(area_light(centres))
    top = draw(shading)
    if draw(st.booleans()):
        top["area_method"] = "sampled"
        top["area_samples"] = draw(st.sampled_from([4, 16]))
    data = {
        "objects": objects,
        "lights": lights,
        "shading": top,
        "render": {"size": REF_SIZE, "background": [0, 0, 0, 0]},
        "camera": draw(drawn_camera()),
    }
    return screen_valid(data)


def _shadowed(data: dict) -> bool:
    return any(li.get("shadow") for li in data["lights"])


FOUND = Path(__file__).parent / "data"


@settings(REF_SETTINGS, max_examples=120)
@given(data=lit_scene_data())
@example(data=yaml.safe_load((FOUND / "shadow_sliver.yaml").read_text()))
def test_random_lights_per_fragment_match_the_exact_reference(session, data):
    if _shadowed(data):
        compare("lights-shadowed", session, data, SHADOW_RMSE, SHADOW_FRAC_OVER_STEP, STEP, SHADOW_MAX)
    else:
        compare("lights-fragment", session, data, LIGHTS_RMSE, LIGHTS_FRAC_OVER_STEP, STEP, LIGHTS_MAX)


@settings(REF_SETTINGS, max_examples=40)
@given(data=lit_scene_data(("vertex", "face"), FLAT_MODELS, shadows=False))
def test_random_lights_per_vertex_and_face_match_the_exact_reference(session, data):
    compare("lights-flat", session, data, LIGHTS_FLAT_RMSE, LIGHTS_FLAT_FRAC_OVER_4, 4 * STEP, FLAT_MAX)
