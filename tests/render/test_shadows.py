"""Shadow maps against the exact reference's shadow rays: a sphere over a floor at 512x512.

Aims (issue 15), with the defaults (pcf 3, 2048 texels (a point light's faces 1024), bias 0.5,
slope 1, normal offset 1): the shadowed floor's IoU against the exact one >= 0.93 for directional
and spot lights, and at most 0.5% of exactly lit floor pixels more than two 8-bit steps too dark
(no acne). Measured here on llvmpipe: IoU 0.996 (directional), 0.996 (spot), 0.992 (point); acne
0.08%, 0.08%, 0.12%.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from lighthouse.exact.scene import reference_image
from lighthouse.frame.passes import passes_for
from lighthouse.scene import resolve, scene_from_text
from lighthouse.shaders import program_features
from tests.helpers import STEP, assert_close, covered
from tests.shadow_helpers import measure, scene_text


@pytest.mark.parametrize("light", ["directional", "spot", "point"])
def test_the_shadow_matches_the_exact_one(session, light):
    m = measure(session, scene_text(light))
    assert m.shadowed > 5000  # a shadow that could be missed
    assert m.iou >= 0.93, m.iou
    assert m.acne <= 0.005, m.acne


@pytest.mark.parametrize("space", ["object", "world", "eye", "screen"])
@pytest.mark.parametrize("light", ["directional", "spot", "point"])
def test_every_lighting_space_casts_the_same_shadow(session, light, space):
    # The lookup carries the point back to world space (u_space_to_world) in every space.
    m = measure(session, scene_text(light, space=space, size=192))
    assert m.shadowed > 600
    assert m.iou >= 0.93, m.iou
    assert m.acne <= 0.005, m.acne


def test_per_vertex_lighting_shadows_at_the_vertices(session):
    # Gouraud: the visibility is the vertex's, interpolated with its colour, so the edge follows the
    # floor's 32x32 grid of vertices: coarser (IoU 0.91 measured), still the shadow.
    m = measure(session, scene_text(precision="vertex"))
    assert 0.85 <= m.iou < 0.97, m.iou
    face = measure(session, scene_text(precision="face"))
    assert face.iou >= 0.93, face.iou


def _off_the_edges(scene, img, ref, light: int = 0) -> np.ndarray:
    """The pixels both cover, less those within 2 of an exact shadow's edge of light ``light`` (the
    floor's, and on the sphere the terminator: the sphere shadows its own far side), where the
    map's texels decide."""
    from scipy.ndimage import binary_dilation, binary_erosion

    from lighthouse.exact.rays import visible
    from lighthouse.exact.scene import reference_inputs

    _, objects, lights = reference_inputs(scene)
    inverses = [np.linalg.inv(o.matrix) for o in objects]
    seen = np.zeros(ref.mask.shape, bool)
    seen[ref.mask] = visible(objects, inverses, ref.position[ref.mask], lights[light])
    assert (ref.mask & ~seen).sum() > 1000  # a shadow to get wrong
    edge = binary_dilation(seen, iterations=2) & ~binary_erosion(seen, iterations=2)
    return covered(img, ref.mask, erode=2) & ~edge


@pytest.mark.parametrize("model", ["phong", "blinn-phong", "half-lambert", "gooch", "cel"])
def test_every_model_is_shadowed_as_the_reference(session, model):
    # The whole image against the reference: ambient in the shadow, the model's terms outside.
    text = scene_text("spot", size=256, model=model).replace(
        "ka: 0, kd: 1, ks: 0", "ka: 0.1, kd: 0.7, ks: 0.5"
    )
    scene = resolve(scene_from_text(text))
    img = session.render(scene)
    ref = reference_image(scene)
    mask = _off_the_edges(scene, img, ref)
    # measured 0.0158 steps (phong); 3x
    assert_close(f"shadow-{model}", img, ref.rgba, mask, rmse=0.048 * STEP, frac=0.01, pixel_tol=3 * STEP)


def test_shadows_are_compiled_only_where_asked():
    plain = resolve(scene_from_text(scene_text(shadow="false", size=64)))
    cast = resolve(scene_from_text(scene_text(shadow="true", size=64)))
    assert "shadow" not in passes_for(plain) and passes_for(cast)[0] == "shadow"
    assert "USE_SHADOWS" not in program_features(plain, plain.nodes[0]).defines()
    d = program_features(cast, cast.nodes[0]).defines()
    assert "USE_SHADOWS" in d and d["NUM_SHADOW_VIEWS"] == "1"
    point = resolve(scene_from_text(scene_text("point", size=64)))
    assert program_features(point, point.nodes[0]).defines()["NUM_SHADOW_VIEWS"] == "6"


def test_a_shadow_darkens_exactly_to_the_unshadowed_lights(session):
    # Two lights, one casting: in its shadow the other light's term alone remains (the reference's
    # split of the terms), so the sum's parts are tested and not only the dark.
    two = scene_text("directional", size=192).replace(
        "lights: [", "lights: [{type: point, position: [-2, 3, 2], intensity: 0.5}, "
    )
    scene = resolve(scene_from_text(two))
    img, ref = session.render(scene), reference_image(scene)
    mask = _off_the_edges(scene, img, ref, light=1)
    m = measure(session, scene_text("directional", size=192))
    assert img[..., 0][m.ref_shadow & mask].min() > 0.05  # the other light still lights it
    # measured 0.029 steps; 3x
    assert_close("two-lights", img, ref.rgba, mask, rmse=0.087 * STEP, frac=0.01, pixel_tol=3 * STEP)


def test_a_custom_model_is_shadowed_as_its_formula(session):
    # The light loop shadows the radiance before RE_Direct, so user GLSL gets it unasked: a
    # Blinn-Phong of the user's against the reference's Blinn-Phong, shadow and all.
    glsl = Path(__file__).parent / "data" / "custom_blinn_phong.glsl"
    text = scene_text("spot", size=192, model="blinn-phong").replace(
        "ka: 0, kd: 1, ks: 0", "ka: 0.1, kd: 0.7, ks: 0.5"
    )
    custom = resolve(scene_from_text(text.replace("model: blinn-phong", f"model: custom, glsl: {glsl}")))
    img = session.render(custom)
    builtin = resolve(scene_from_text(text))
    ref = reference_image(builtin)
    mask = _off_the_edges(builtin, img, ref)
    # measured 0.0181 steps; 3x
    assert_close("shadow-custom", img, ref.rgba, mask, rmse=0.055 * STEP, frac=0.01, pixel_tol=3 * STEP)


def test_explain_and_shaders_show_the_shadow_pass():
    from lighthouse.frame.explain import explain
    from lighthouse.shaders import SHADOW_STAGES, scene_programs

    scene = resolve(
        scene_from_text(scene_text("point", size=64).replace("shadow: true", "shadow: {filter: none}"))
    )
    lines = explain(scene)
    assert "  passes: shadow, forward" in lines
    assert any("lights[0] (point): 6 views of 1024^2" in line and "; none;" in line for line in lines)
    shadow = [p for p in scene_programs(scene) if p[0] == "shadow"]
    assert [(p[1], p[2]) for p in shadow] == [(SHADOW_STAGES, {"POSITION_LOC": "0", "SHADOW_RADIAL": None})]


def test_an_atlas_too_large_is_a_located_error(session):
    from lighthouse.errors import SceneError

    big = "{type: spot, position: [0, 3, 0], shadow: {resolution: 8192}}"
    text = scene_text(big, size=32).replace("lights: [", f"lights: [{big}, {big}, ")
    with pytest.raises(
        SceneError, match=r"<scene>:\d+:\d+: lights\[2\]\.shadow: the shadow maps need a 16384x16384"
    ):
        session.render(resolve(scene_from_text(text)))
    small = text.replace("resolution: 8192", "resolution: 512")
    assert session.render(resolve(scene_from_text(small))).shape == (32, 32, 4)  # the same lights, smaller


@pytest.mark.parametrize("light", ["spot", "point"])
def test_an_area_light_beside_a_shadowed_light(session, light):
    """The two halves of the lights issue in one scene: an unshadowed rect light (area lights cast
    none) lights the shadow of a shadowed point or spot light, the light texture holding both kinds
    of record (the shadow slots in the point and spot records, the rect's after them), as the
    reference has it."""
    rect = (
        "{type: rect, position: [-1.5, 2.5, 1], direction: [0.4, -1, -0.2], size: [1.5, 1], intensity: 0.8}, "
    )
    text = scene_text(light, size=192).replace("lights: [", "lights: [" + rect)
    scene = resolve(scene_from_text(text))
    assert scene.light_counts["rect"] == 1 and scene.light_counts[light] == 1
    img, ref = session.render(scene), reference_image(scene)
    mask = _off_the_edges(scene, img, ref, light=1)
    shadow_only = measure(session, scene_text(light, size=192))
    assert img[..., 0][shadow_only.ref_shadow & mask].mean() > 0.02  # the rect lights the shadow
    # measured 0.032 steps (point); 3x
    assert_close(
        f"area-beside-{light}", img, ref.rgba, mask, rmse=0.097 * STEP, frac=0.01, pixel_tol=3 * STEP
    )


def test_a_directional_map_is_fitted_to_what_the_view_holds(session):
    """An object out of view (a large plate far to the side) does not spread the map's texels, and
    a caster out of view (a plate between the light and the floor, above the frame) still casts
    into it: the receivers in view, and every caster over them."""
    from lighthouse.frame.shadow_fit import shadow_layout

    base = scene_text(size=192)
    far_side = base.replace(
        "objects:\n", "objects:\n  - {mesh: plane, scale: 20, translate: [400, 0, -400]}\n"
    )
    texel = lambda text: shadow_layout(resolve(scene_from_text(text))).views[0].texel  # noqa: E731
    assert texel(far_side) == pytest.approx(texel(base), rel=1e-9)
    whole_scene = 2 * 420 / 2048  # the plate's far edge from the floor's, at least, had it counted
    assert texel(far_side) < whole_scene / 20
    # A plate 7 above the floor, out of the frame (70 degrees off the view's axis), its shadow on
    # the floor in view: a caster the map must hold though the camera does not see it.
    above = base.replace(
        "shading:",
        "  - {mesh: plane, scale: 0.8, translate: [3, 7, 1.5], material: {color: [1, 1, 1]}}\nshading:",
    )
    m = measure(session, above)
    assert (m.ref.object_index == 2).sum() == 0  # out of view
    assert (
        m.ref_shadow.sum() > 1.1 * measure(session, base).ref_shadow.sum()
    )  # its shadow is in view (1508 vs 1324)
    assert m.iou >= 0.93, m.iou
