"""Screen space (shading.space: screen, issue #11): deferred shading equals eye space within an
8-bit step on every model and light type, per fragment and per face, on a hierarchy scene, and
matches the exact reference; what it cannot do is a located error; objects of other spaces, the
outlines and the post-process share its frame.

Why one step holds: the lighting pass runs eye space's own light loop and model chunks on the
surface stored per pixel, so what differs is the storage (the shipped layout: a 16-bit octahedral
normal, about 3e-5 rad, and the position from the 24-bit depth buffer, about 1e-5 of the depth) and
float rounding in another order. Ramp models quantise: a pixel whose I' sits within that error of a
band's edge may take the other band (as eye against world does), so for them a few pixels beyond a
step are allowed, and counted.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from lighthouse.exact.scene import reference_image
from lighthouse.scene import gbuffer_layouts, resolve, scene_from_text
from lighthouse.scene.model import MODELS, RAMP_MODELS
from tests.helpers import STEP, assert_close, covered, run_cli

CUSTOM = Path(__file__).parent / "data" / "custom_blinn_phong.glsl"
LIGHTS = {
    "point": "{type: point, position: [2, 3, 3], attenuation: [1, 0.1, 0.02]}",
    "directional": "{type: directional, direction: [1, -1, -0.5], intensity: 0.6}",
    "spot": "{type: spot, position: [-2, 3, 1], direction: [2, -3, -1], inner: 12, outer: 22, range: 9}",
}
LIGHTS["all"] = ", ".join(LIGHTS.values())

HIERARCHY = """
camera: {{position: [1, 2, 6], target: [0, 0.3, 0], fov: 40}}
lights: [{lights}]
objects:
  - {{name: rig, mesh: null, translate: [0.2, 0.1, -0.3], rotate: [10, 35, -5], scale: 1.3}}
  - {{name: ball, parent: rig, mesh: sphere, detail: 32, translate: [0.5, 0, 0], rotate: [0, 0, 20], scale: 0.8,
     material: {{ks: 0.6, shininess: 40}}}}
  - {{name: head, parent: ball, mesh: cube, translate: [0, 1.1, 0], rotate: [20, 30, 0], scale: 0.35}}
  - {{name: floor, mesh: plane, detail: 4, translate: [0, -1.2, 0], scale: 3, rotate: [0, 20, 0]}}
shading: {{model: {model}, precision: {precision}, space: {space}}}
render: {{size: [160, 120], background: [0, 0, 0, 0]{render}}}
{extra}
"""


def hierarchy(space, model="blinn-phong", precision="fragment", lights="all", render="", extra=""):
    if model == "custom":
        model = f"custom, glsl: {CUSTOM}"  # a Blinn-Phong of the user's
    text = HIERARCHY.format(
        lights=LIGHTS[lights],
        model=model,
        precision=precision,
        space=space,
        render=render,
        extra=extra,
    )
    return resolve(scene_from_text(text, "s.yaml"))


def steps(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Per pixel, the largest channel difference in 8-bit steps of the linear value as an image
    shows it (clamped to [0, 1]: past 1 both are white)."""
    return np.abs(np.clip(a, 0, 1) - np.clip(b, 0, 1))[..., :3].max(axis=-1) / STEP


def assert_within_a_step(name: str, eye: np.ndarray, screen: np.ndarray, model: str) -> None:
    d = steps(eye, screen)
    # (physical's diffuse carries a BRDF's 1/pi, which the lecture's models leave out)
    lit = 0.3 / np.pi if model == "physical" else 0.3
    assert eye[..., :3].max() > lit, "the scene is lit: agreement is not of two black images"
    if model in RAMP_MODELS:
        beyond = (d > 1.0).mean()
        assert beyond <= 0.002, f"{name}: {beyond:.3%} of pixels beyond a step (band edges)"
    else:
        assert d.max() <= 1.0, f"{name}: {d.max():.2f} steps"


@pytest.mark.parametrize("lights", ["point", "directional", "spot", "all"])
@pytest.mark.parametrize("model", MODELS)
def test_screen_equals_eye_per_fragment(session, model, lights):
    eye = session.render(hierarchy("eye", model, lights=lights))
    drawn = session.draw(hierarchy("screen", model, lights=lights))
    assert drawn.passes == ("gbuffer", "lighting")  # deferred: no forward pass drew
    assert_within_a_step(f"{model}/{lights}", eye, drawn.image, model)
    assert np.array_equal(eye[..., 3], drawn.image[..., 3])  # the same pixels covered


@pytest.mark.parametrize("model", MODELS)
def test_screen_equals_eye_per_face(session, model):
    """Per face: the geometry pass stores the flat face normal (the unwelded mesh's)."""
    eye = session.render(hierarchy("eye", model, "face"))
    screen = session.render(hierarchy("screen", model, "face"))
    assert_within_a_step(f"face/{model}", eye, screen, model)
    smooth = session.render(hierarchy("screen", model, "fragment"))
    assert steps(screen, smooth).max() > 2, "per face differs from per fragment: the flat normal is used"


@pytest.mark.parametrize("model", ["lambert", "half-lambert", "phong", "blinn-phong"])
def test_screen_space_matches_the_exact_reference(session, model):
    """As tests/render/test_models_vs_reference.py bounds forward shading: RMSE below 0.17 step (3x
    the 0.056 measured)."""
    text = f"""
camera: {{position: [0.3, 0.4, 3.5], target: [0, 0, 0], fov: 45}}
lights: [{LIGHTS["all"]}]
objects:
  - {{mesh: sphere, detail: 64, material: {{color: [0.8, 0.3, 0.2], ka: 0.1, kd: 0.7, ks: 0.5, shininess: 32}}}}
shading: {{model: {model}, precision: fragment, space: screen}}
render: {{size: [192, 192], background: [0, 0, 0, 0]}}
"""
    scene = resolve(scene_from_text(text))
    gl = session.render(scene)
    ref = reference_image(scene)
    mask = covered(gl, ref.mask)
    assert mask.mean() > 0.3
    # measured 0.0556 steps (phong); 3x
    assert_close(f"screen-{model}", gl, ref.rgba, mask, rmse=0.17 * STEP, frac=0.001)


def test_orthographic_screen_space_equals_eye(session):
    """The position is rebuilt along the pixel's ray: parallel rays for an orthographic camera."""
    extra = "camera: {position: [1, 2, 6], target: [0, 0.3, 0], projection: orthographic, height: 5}"
    text = HIERARCHY.replace("camera: {{position: [1, 2, 6], target: [0, 0.3, 0], fov: 40}}\n", "")
    make = lambda space: resolve(  # noqa: E731
        scene_from_text(
            text.format(
                lights=LIGHTS["all"], model="phong", precision="fragment", space=space, render="", extra=extra
            )
        )
    )
    assert_within_a_step("ortho", session.render(make("eye")), session.render(make("screen")), "phong")


@pytest.mark.parametrize("layout", ["f32", "f16-depth", "oct16-depth"])
def test_each_layout_within_a_step_of_eye(session, layout):
    eye = session.render(hierarchy("eye"))
    screen = session.render(hierarchy("screen", render=f", gbuffer: {layout}"))
    assert_within_a_step(layout, eye, screen, "blinn-phong")


NEAR_LIGHT = """
camera: {position: [0, 3, 4], target: [0, 0, 0]}
lights: [{type: point, position: [0.3, 0.15, 0.2], intensity: 2, range: 0.6}]
objects: [{mesh: plane, scale: 3, material: {color: [0.7, 0.7, 0.7]}}]
shading: {model: blinn-phong, precision: fragment, space: SPACE}
render: {size: [256, 256]RENDER}
"""


def test_half_float_depth_fails_near_a_light_and_is_not_shipped(session):
    """The failure that ruled f16 out (bench/screen_space.py measures it on every layout): a light
    0.15 above the floor, where a position error of depth * 2^-11 (about 2 mm at a depth of 4)
    moves N.L and the distance enough to show; the shipped layout stays within a step there."""
    scene = lambda space, render="": resolve(  # noqa: E731
        scene_from_text(NEAR_LIGHT.replace("SPACE", space).replace("RENDER", render))
    )
    eye = session.render(scene("eye"))
    half = session.render(scene("screen", ", gbuffer: f16"))
    shipped = session.render(scene("screen"))
    assert steps(eye, half).max() > 3, "f16's eye depth is too coarse near a light (measured 13 steps)"
    assert steps(eye, shipped).max() <= 1.0
    assert gbuffer_layouts.SHIPPED != "f16"
    assert gbuffer_layouts.chosen("auto", 1).name == gbuffer_layouts.SHIPPED


LAMP_ON_FLOOR = """
camera: {position: [0, 3, 4], target: [0, 0, 0]}
lights: [{type: point, position: [0.3, 0, 0.2], intensity: 2, range: 2}]
objects: [{mesh: plane, scale: 3, material: {color: [0.7, 0.7, 0.7], ks: 0.8, shininess: 8}}]
shading: {model: MODEL, precision: fragment, space: SPACE}
render: {size: [256, 256]RENDER}
"""


@pytest.mark.parametrize("model", ["phong", "blinn-phong"])
@pytest.mark.parametrize("layout", gbuffer_layouts.NAMES[1:])
def test_a_light_lying_on_a_floor_lights_no_specular_from_the_stored_normal(session, model, layout):
    """A light in the floor's plane: N.L = 0 exactly, so only the ambient shows, as in eye space.
    The geometry buffer's normal is off by its precision, which put N.L on both sides of the forward
    pass's terminator (1e-5): a speckled specular over 10.6% of the floor, up to 53 steps, with the
    shipped layout (found by tests/property/test_random_lights.py). Each layout's terminator is its
    normal's precision (gbuffer_layouts.py): measured 0 steps on every layout, either model."""
    scene = lambda space, render="": resolve(  # noqa: E731
        scene_from_text(
            LAMP_ON_FLOOR.replace("MODEL", model).replace("SPACE", space).replace("RENDER", render)
        )
    )
    eye = session.render(scene("eye"))
    screen = session.render(scene("screen", f", gbuffer: {layout}"))
    assert eye[..., 3].mean() > 0.5 and 0.05 < eye[..., :3].max() < 0.08  # the floor, its ambient alone
    assert steps(eye, screen).max() <= 1.0


def test_auto_layout_falls_back_to_floats_past_half_float_indices():
    assert gbuffer_layouts.chosen("auto", 2048).albedo_dtype == "f2"
    assert gbuffer_layouts.chosen("auto", 2049).name == "f32"
    assert gbuffer_layouts.chosen("f16", 10).name == "f16"


def test_objects_of_other_spaces_share_the_frame(session):
    """The ball in screen space, the floor and head in eye space: the forward pass runs after the
    lighting pass and tests against the geometry pass's depth, so occlusion holds both ways."""
    text = HIERARCHY.format(
        lights=LIGHTS["all"], model="blinn-phong", precision="fragment", space="eye", render="", extra=""
    ).replace(
        "material: {ks: 0.6, shininess: 40}}", "material: {ks: 0.6, shininess: 40}, shading: {space: screen}}"
    )
    mixed = resolve(scene_from_text(text))
    assert [n.name for n in mixed.screen_lit] == ["ball"]
    drawn = session.draw(mixed)
    assert drawn.passes == ("gbuffer", "lighting", "forward")
    eye = session.render(hierarchy("eye"))
    assert_within_a_step("mixed", eye, drawn.image, "blinn-phong")


@pytest.mark.parametrize(
    "outline", ["{method: sobel}", "{method: canny, source: depth}", "{method: canny, source: normal}"]
)
def test_post_outlines_read_the_same_geometry_buffer(session, outline):
    extra = f"outline: {outline}"
    eye = session.draw(hierarchy("eye", extra=extra))
    screen = session.draw(hierarchy("screen", extra=extra))
    method = outline.split("method: ")[1].split(",")[0].rstrip("}")
    assert screen.passes == ("gbuffer", "lighting", method)  # no second geometry pass
    assert eye.passes == ("forward", method)
    plain = session.render(hierarchy("screen"))
    lines = steps(screen.image, plain) > 10
    assert lines.mean() > 0.01, "the outline drew lines"
    agree = (steps(eye.image, screen.image) <= 1.0).mean()
    assert agree > 0.995, f"{1 - agree:.2%} of pixels differ beyond a step"


def test_hull_outline_tests_against_the_geometry_pass_depth(session):
    extra = "outline: {method: hull, width: 3}"
    eye = session.render(hierarchy("eye", extra=extra))
    drawn = session.draw(hierarchy("screen", extra=extra))
    assert drawn.passes == ("gbuffer", "lighting", "outline")
    assert (steps(eye, drawn.image) > 1.0).mean() < 0.002


def test_two_sided_albedo_map_and_vertex_colours_in_screen_space(session, tmp_path, monkeypatch):
    from pathlib import Path

    from tests.render.test_mesh_materials import car

    monkeypatch.chdir(Path(__file__).parents[2] / "scenes")
    below = """
camera: {position: [0.5, -3, 1], target: [0, 0, 0], up: [0, 0, -1]}
lights: [{type: point, position: [0.3, -1.5, 0.4]}]
objects: [{mesh: plane, material: {albedo_map: textures/checker.png}}]
shading: {model: blinn-phong, space: SPACE}
render: {size: [128, 128], background: [0, 0, 0, 0]}
"""
    a, b = (session.render(resolve(scene_from_text(below.replace("SPACE", s)))) for s in ("eye", "screen"))
    assert a[..., :3].max() > 0.1  # the underside is lit through the flipped normal
    assert steps(a, b).max() <= 1.0
    cars = {s: car(tmp_path, "blinn-phong", "fragment", [f"shading.space={s}"]) for s in ("eye", "screen")}
    assert steps(session.render(cars["eye"]), session.render(cars["screen"])).max() <= 1.0


def test_4096_lights_in_screen_space_equal_one_light(session):
    from tests.render.test_many_lights import COLOR, EXTRA, MANY, POSITION, POWER, _point

    def lit(lights):
        text = HIERARCHY.format(
            lights=", ".join(lights),
            model="blinn-phong",
            precision="fragment",
            space="screen",
            render="",
            extra="",
        )
        return session.render(resolve(scene_from_text(text)))

    one = lit([_point(POSITION, COLOR, POWER, EXTRA)])
    many = lit([_point(POSITION, COLOR, POWER / MANY, EXTRA)] * MANY)
    assert one[..., :3].max() > 0.3
    assert steps(one, many).max() <= 1.0


def test_nothing_visible_is_seen_in_screen_space(session):
    text = HIERARCHY.format(
        lights=LIGHTS["point"], model="lambert", precision="fragment", space="screen", render="", extra=""
    ).replace(
        "camera: {position: [1, 2, 6], target: [0, 0.3, 0], fov: 40}",
        "camera: {position: [0, 0, 50], target: [0, 0, 60], near: 1, far: 5}",
    )
    drawn = session.draw(resolve(scene_from_text(text)))
    assert drawn.covered is False
    assert session.draw(hierarchy("screen")).covered is True


def write(tmp_path, text: str):
    path = tmp_path / "s.yaml"
    path.write_text(text)
    return path


def test_per_vertex_screen_space_is_a_located_error(tmp_path, capsys):
    path = write(
        tmp_path,
        "objects:\n  - {mesh: sphere}\n  - {mesh: cube, shading: {precision: vertex}}\nshading: {space: screen}\n",
    )
    assert run_cli("render", str(path), "-o", str(tmp_path / "o.png")) == 2
    err = capsys.readouterr().err
    assert f"{path}:3:" in err and "objects[1].shading.precision" in err
    assert "per-vertex (Gouraud) shading cannot be lit in screen space" in err
    assert not (tmp_path / "o.png").exists()


def test_multisampled_screen_space_is_a_located_error(tmp_path, capsys):
    path = write(tmp_path, "objects: [{mesh: sphere}]\nshading: {space: screen}\nrender: {samples: 4}\n")
    assert run_cli("render", str(path), "-o", str(tmp_path / "o.png")) == 2
    err = capsys.readouterr().err
    assert f"{path}:3:" in err and "render.samples" in err and "one sample per pixel" in err
    # the same scene in eye space multisamples
    path.write_text("objects: [{mesh: sphere}]\nshading: {space: eye}\nrender: {samples: 4}\n")
    assert run_cli("render", str(path), "-o", str(tmp_path / "o.png")) == 0


def test_explain_lists_both_programs_the_layout_and_the_passes(tmp_path, capsys):
    path = write(
        tmp_path, "objects: [{mesh: sphere}, {mesh: cube, shading: {space: eye}}]\nshading: {space: screen}\n"
    )
    assert run_cli("render", str(path), "--explain", "-o", str(tmp_path / "o.png")) == 0
    out = capsys.readouterr().out
    assert "gbuffer: objects[0]" in out or "gbuffer: sphere" in out
    assert "lighting:" in out and "USE_LIGHT_TILES" in out and "forward:" in out
    assert "passes: gbuffer, lighting, forward" in out
    assert f"geometry buffer: {gbuffer_layouts.SHIPPED}" in out


def test_compare_varies_all_four_spaces(tmp_path):
    path = write(
        tmp_path,
        "lights: [{type: point, position: [2, 3, 3]}]\nobjects: [{mesh: sphere, detail: 24}]\n"
        "render: {size: [64, 64]}\n",
    )
    out = tmp_path / "sheet.png"
    code = run_cli(
        "compare", str(path), "--vary", "shading.space=object,world,eye,screen", "--json", "-o", str(out)
    )
    assert code == 0 and out.exists()
    import json

    cells = json.loads(out.with_suffix(".json").read_text())["cells"]
    assert [c["label"] for c in cells] == [f"shading.space={s}" for s in ("object", "world", "eye", "screen")]
    assert all(c["failed"] is None and c["exit_code"] == 0 for c in cells)


def test_shaders_prints_both_passes_programs(tmp_path, capsys):
    path = write(tmp_path, "objects: [{mesh: sphere}, {mesh: plane}]\nshading: {space: screen}\n")
    assert run_cli("shaders", str(path)) == 0
    out = capsys.readouterr().out
    # the sphere and the (two-sided) plane differ in their surface, not in their lighting
    assert out.count("(gbuffer pass)") == 2 and out.count("(lighting pass)") == 1
    assert "// ---- deferred/geometry.frag" in out and "// ---- deferred/lighting.frag" in out
    assert "void gbuffer_surface" in out  # the assembled source, includes resolved
