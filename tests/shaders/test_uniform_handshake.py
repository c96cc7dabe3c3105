"""Uniforms are a checked handshake between Python and GLSL, over every built-in program variant:
each uniform a compiled program keeps is supplied by its pass (else it would silently stay 0), and
each supplied name the program lacks is one the pass's optional set allows, with its reason
(lighthouse/frame/uniforms.py). The names come from the passes themselves (forward.supplied_uniforms,
outlines.outline_uniforms, what PostPass recorded), so the test follows whatever they supply."""

from __future__ import annotations

import itertools
from pathlib import Path

import pytest

from lighthouse.errors import ShaderError
from lighthouse.frame import forward
from lighthouse.frame.outlines import HULL_STAGES, WIRE_STAGES, outline_uniforms
from lighthouse.frame.uniforms import (
    FORWARD_OPTIONAL,
    GEOMETRY_OPTIONAL,
    LIGHTING_OPTIONAL,
    OUTLINE_OPTIONAL,
    POST_OPTIONAL,
    active_uniforms,
    bind,
    missing,
)
from lighthouse.scene import gbuffer_layouts, resolve, scene_from_text
from lighthouse.scene.model import MODELS
from lighthouse.shaders.features import outline_features
from tests.render.test_mesh_materials import car

ROOT = Path(__file__).parents[2]
CUSTOM = ROOT / "tests/render/data/custom_blinn_phong.glsl"
BUILTINS = ROOT / "tests/render/data/custom_builtins.glsl"
LIGHTS = {
    "point": "{type: point}",
    "directional": "{type: directional}",
    "spot": "{type: spot}",
    "rect": "{type: rect}",
    "disk": "{type: disk}",
}
AREA_METHODS = ("representative", "sampled", "ltc")
MIXES = [("point", "directional", "spot"), ("point",), ("directional",), ("spot",), ()]


def scene(
    model="blinn-phong",
    precision="fragment",
    space="world",
    lights=MIXES[0],
    shading="",
    extra="",
    render="",
    shadow=False,
):
    if (
        model == "custom" and "glsl:" not in shading
    ):  # a Blinn-Phong of the user's: it reads every material uniform
        shading += f", glsl: {CUSTOM}"
    text = (
        f"lights: [{', '.join(_light(t, shadow) for t in lights)}]\n"
        f"shading: {{model: {model}, precision: {precision}, space: {space}{shading}}}\n"
        f"render: {{size: [16, 16]{render}}}\n"
        f"{extra}"
    )
    if "objects:" not in extra:
        text += "objects: [{mesh: sphere, detail: 4}]\n"
    return resolve(scene_from_text(text, "s.yaml"))


def _light(t: str, shadow: bool) -> str:
    return LIGHTS[t].replace("}", ", shadow: true}") if shadow else LIGHTS[t]


def car_for(tmp_path: Path, model: str, precision: str, overrides=()):
    custom = [f"shading.glsl={CUSTOM}"] if model == "custom" else []
    return car(tmp_path, model, precision, [*overrides, *custom])


def maps_for(
    tmp_path: Path, model: str, precision: str, space: str = "world", metal_rough: bool = False, normal=False
):
    """A glTF quad with occlusion and emissive maps (USE_OCCLUSION_MAP, USE_EMISSIVE_MAP), with a
    metallic-roughness map (USE_METAL_ROUGH_MAP, the physical model's), or a normal map alone
    (USE_NORMAL_MAP)."""
    from tests.render.test_material_maps import write, write_metal_rough
    from tests.render.test_normal_maps import write as write_normal_map

    folder = tmp_path / f"maps-{model}-{precision}-{space}-{metal_rough}-{normal}"
    folder.mkdir(exist_ok=True)
    if normal:
        write_normal_map(folder)
    else:
        write_metal_rough(folder) if metal_rough else write(folder)
    glsl = f", glsl: {CUSTOM}" if model == "custom" else ""
    text = (
        f"lights: [{LIGHTS['point']}]\nshading: {{model: {model}, precision: {precision}, space: {space}{glsl}}}\n"
        "render: {size: [16, 16]}\nobjects: [{mesh: m.gltf}]\n"
    )
    return resolve(scene_from_text(text, str(folder / "s.yaml")))


def handshake(active: set[str], supplied: set[str], optional: dict[str, str]) -> list[str]:
    """What is wrong between one program and its pass: uniforms nobody supplies, supplied names the
    program lacks that may not be missing."""
    wrong = [f"{name}: declared by the program, supplied by nobody" for name in sorted(active - supplied)]
    wrong += [
        f"{name}: supplied, not in the program, not optional"
        for name in sorted(supplied - active)
        if name not in optional
    ]
    return wrong


def forward_variants(tmp_path: Path):
    """Scenes covering every model x precision x space, every light-type mix, and each flag."""
    for model, precision, space in itertools.product(
        MODELS, ("face", "vertex", "fragment"), ("object", "world", "eye")
    ):
        yield scene(model, precision, space)
    for model, lights in itertools.product(MODELS, MIXES[1:]):
        yield scene(model, lights=lights)
    ramp_models = [m for m in MODELS if m.startswith("cel")]
    for model in MODELS:
        yield scene(model, extra="camera: {projection: orthographic}\n")  # u_view_dir, not u_eye
        yield scene(model, precision="vertex", extra="outline: {method: sobel}\n")  # USE_GBUFFER
        yield scene(model, shading=", renormalize: false")  # SKIP_RENORMALIZE
        yield scene(model, extra="objects: [{mesh: plane}]\n")  # USE_TWO_SIDED (an open mesh)
        yield scene(
            model,
            extra="objects: [{mesh: sphere, detail: 4, material: {albedo_map: textures/checker.png}}]\n",
        )
        yield scene(
            model, extra="objects: [{mesh: sphere, detail: 4, material: {emissive: [0.2, 0.1, 0]}}]\n"
        )
        for precision in ("vertex", "fragment"):  # USE_ALPHA_MASK, with the map's alpha and without
            cut = "albedo_map: textures/checker.png, alpha_mode: mask"
            yield scene(
                model, precision, extra=f"objects: [{{mesh: sphere, detail: 4, material: {{{cut}}}}}]\n"
            )
            yield scene(model, precision, extra="objects: [{mesh: plane, material: {alpha_mode: mask}}]\n")
            see = "albedo_map: textures/checker.png, alpha_mode: blend"  # USE_ALPHA_BLEND, map and not
            yield scene(
                model, precision, extra=f"objects: [{{mesh: sphere, detail: 4, material: {{{see}}}}}]\n"
            )
            yield scene(model, precision, extra="objects: [{mesh: plane, material: {alpha_mode: blend}}]\n")
        for precision in ("face", "vertex", "fragment"):
            yield car_for(tmp_path, model, precision)  # USE_VERTEX_COLOR (a glTF part with colours)
            yield maps_for(tmp_path, model, precision)  # USE_OCCLUSION_MAP, USE_EMISSIVE_MAP
            if model == "physical":
                yield maps_for(tmp_path, model, precision, metal_rough=True)  # USE_METAL_ROUGH_MAP
        yield maps_for(tmp_path, model, "fragment", normal=True)  # USE_NORMAL_MAP
        yield maps_for(tmp_path, model, "fragment", "object", normal=True)  # no normal matrix
    # Area lights under each area-light specular method (ltc: the table's sampler, u_ltc).
    for model, method, precision in itertools.product(MODELS, AREA_METHODS, ("vertex", "fragment")):
        yield scene(model, precision, lights=("rect", "disk"), shading=f", area_method: {method}")
    for model, method, band in itertools.product(ramp_models, ("ramp", "branches"), (True, False)):
        shading = f", cel_method: {method}" + (", cel_specular: 0.9" if band else "")
        yield scene(model, shading=shading)
        yield scene(model, shading=shading, extra="camera: {projection: orthographic}\n")
    for model in ("gooch", "cel-gooch"):
        yield scene(model, shading=", gooch: {reserialize: false}")
    yield scene("custom", shading=f", glsl: {BUILTINS}")  # the built-ins of user GLSL
    # USE_SHADOWS: every model and precision in world space, the other spaces, each light alone.
    for model, precision in itertools.product(MODELS, ("face", "vertex", "fragment")):
        yield scene(model, precision, shadow=True)
    for space, lights in itertools.product(("object", "eye"), MIXES[:4]):
        yield scene(space=space, lights=lights, shadow=True)
    yield scene(shadow=True, extra="objects: [{mesh: plane}]\n")


def test_every_forward_variant_shakes_hands(session, tmp_path, monkeypatch):
    monkeypatch.chdir(ROOT / "scenes")  # the albedo map's path
    monkeypatch.setenv("LIGHTHOUSE_ALLOW_READ", str(CUSTOM.parent))  # the custom models, named absolutely
    frame = session.frame
    frame.gpu.use()
    seen: dict[tuple, tuple[set[str], set[str]]] = {}
    for sc in forward_variants(tmp_path):
        for node, features, program in frame.named["forward"].programs_for(sc):
            supplied = set(forward.supplied_uniforms(sc, node))
            active = active_uniforms(program)
            assert handshake(active, supplied, FORWARD_OPTIONAL) == [], features
            seen[features.key] = (active, supplied)
    keys = [dict(k) if isinstance(k, tuple) else k for k in seen]
    assert len(seen) > 150, "the sweep compiled fewer variants than it means to"
    flags = {
        "USE_ALBEDO_MAP",
        "USE_VERTEX_COLOR",
        "USE_GBUFFER",
        "USE_CEL_SPECULAR",
        "USE_RAMP_BRANCHES",
        "USE_RAMP_TEXTURE",
        "PROJECTION_ORTHOGRAPHIC",
        "USE_TWO_SIDED",
        "SKIP_RENORMALIZE",
        "GOOCH_RESERIALIZE",
        "USE_SHADOWS",
        "USE_OCCLUSION_MAP",
        "USE_EMISSIVE_MAP",
        "USE_METAL_ROUGH_MAP",
        "USE_NORMAL_MAP",
        "USE_ALPHA_BLEND",
    }
    defined = {name for k in seen for name, _ in k}
    assert flags <= defined, f"flags no variant set: {flags - defined}; keys: {keys[:1]}"
    # The optional set is no larger than the variants need: each name in it is missing from some
    # program (else it need not be optional) and kept by another (else nobody reads it).
    absent = set().union(*(s - a for a, s in seen.values()))
    kept = set().union(*(a for a, _ in seen.values()))
    assert sorted(set(FORWARD_OPTIONAL) - absent) == [], "optional, yet no variant lacks it"
    supplied_ever = set().union(*(s for _, s in seen.values()))
    assert sorted(supplied_ever - kept) == [], "supplied, yet no variant reads it"


def screen_variants(tmp_path: Path):
    """Screen space: every model x precision it takes, every light mix, each flag and layout."""
    for model, precision in itertools.product(MODELS, ("face", "fragment")):
        yield scene(model, precision, "screen")
    for model, lights in itertools.product(MODELS, MIXES[1:]):
        yield scene(model, space="screen", lights=lights)
    for model in MODELS:
        yield scene(model, space="screen", extra="camera: {projection: orthographic}\n")
        yield scene(model, space="screen", shading=", renormalize: false")
        yield scene(model, space="screen", extra="objects: [{mesh: plane}]\n")
        yield scene(
            model,
            space="screen",
            extra="objects: [{mesh: sphere, detail: 4, material: {albedo_map: textures/checker.png}}]\n",
        )
        cut = "albedo_map: textures/checker.png, alpha_mode: mask"  # the geometry pass's USE_ALPHA_MASK
        yield scene(
            model, space="screen", extra=f"objects: [{{mesh: sphere, detail: 4, material: {{{cut}}}}}]\n"
        )
        yield scene(model, space="screen", extra="objects: [{mesh: plane, material: {alpha_mode: mask}}]\n")
        yield car_for(tmp_path, model, "fragment", ["shading.space=screen"])
        yield maps_for(tmp_path, model, "fragment", "screen")  # the maps' uniforms, supplied and not read
        yield maps_for(tmp_path, model, "fragment", "screen", metal_rough=True)
        yield maps_for(tmp_path, model, "fragment", "screen", normal=True)  # the geometry pass's map
    for layout, lights in itertools.product(gbuffer_layouts.TABLE, MIXES):
        yield scene(space="screen", lights=lights, render=f", gbuffer: {layout}")
    for model, method in itertools.product([m for m in MODELS if m.startswith("cel")], ("ramp", "branches")):
        yield scene(model, space="screen", shading=f", cel_method: {method}, cel_specular: 0.9")
    for model in ("gooch", "cel-gooch"):
        yield scene(model, space="screen", shading=", gooch: {reserialize: false}")
    yield scene("custom", space="screen", shading=f", glsl: {BUILTINS}")
    for model, method in itertools.product(MODELS, AREA_METHODS):
        yield scene(model, space="screen", lights=("rect",), shading=f", area_method: {method}")
    for model, lights in itertools.product(MODELS, MIXES[:4]):
        yield scene(model, space="screen", lights=lights, shadow=True)


def test_every_screen_space_variant_shakes_hands(session, tmp_path, monkeypatch):
    monkeypatch.chdir(ROOT / "scenes")  # the albedo map's path
    monkeypatch.setenv("LIGHTHOUSE_ALLOW_READ", str(CUSTOM.parent))  # the custom models, named absolutely
    frame = session.frame
    for sc in screen_variants(tmp_path):
        frame.render(sc)
    for done, optional, least in (
        (frame.named["gbuffer"], GEOMETRY_OPTIONAL, 8),  # the surface alone: shared by every model
        (frame.named["lighting"], LIGHTING_OPTIONAL, 60),
    ):
        recorded = list(done.supplied.values())
        assert len(recorded) >= least, "the sweep compiled fewer variants than it means to"
        absent: set[str] = set()
        for program, supplied in recorded:
            active = active_uniforms(program)
            assert handshake(active, supplied, optional) == [], sorted(supplied)
            absent |= supplied - active
        assert absent == set(optional), "each optional name is missing from some variant"


@pytest.mark.parametrize("projection", ["perspective", "orthographic"])
def test_every_outline_variant_shakes_hands(session, projection):
    frame = session.frame
    frame.gpu.use()
    absent: set[str] = set()
    for outline in ("{method: hull}", "{method: hull, units: world, width: 0.05}", "{method: wireframe}"):
        sc = scene(extra=f"camera: {{projection: {projection}}}\noutline: {outline}\n")
        w, h = sc.render.size
        view, proj = sc.view.view_matrix(), sc.view.projection_matrix(w / h)
        for node in sc.nodes:
            stages = HULL_STAGES if node.outline.method == "hull" else WIRE_STAGES
            program = frame.programs.get(stages, outline_features(node))
            supplied = set(outline_uniforms(sc, node, view, proj))
            active = active_uniforms(program)
            assert handshake(active, supplied, OUTLINE_OPTIONAL) == [], outline
            absent |= supplied - active
        frame.render(sc)  # and the pass binds them without an error
    assert absent == set(OUTLINE_OPTIONAL)  # each optional name is missing from some variant


def test_every_post_pass_shakes_hands(session):
    frame = session.frame
    outlines = ["{method: sobel}"] + [
        f"{{method: canny, source: {s}}}" for s in ("depth", "normal", "color", "luminance")
    ]
    for outline in outlines:
        frame.render(scene(extra=f"outline: {outline}\n"))
        for layout in gbuffer_layouts.TABLE:  # screen space's frames: the post reads its layout
            frame.render(scene(space="screen", render=f", gbuffer: {layout}", extra=f"outline: {outline}\n"))
    recorded = list(frame.named["post"].supplied.values())
    assert len(recorded) >= 10  # sobel, dilate, composite, 4 canny sources, blur, nms, hysteresis, changed
    absent: set[str] = set()
    for program, supplied in recorded:
        active = active_uniforms(program)
        assert handshake(active, supplied, POST_OPTIONAL) == [], sorted(supplied)
        absent |= supplied - active
    assert absent == set(POST_OPTIONAL)


def test_the_handshake_fails_where_it_should(session):
    """Both directions can fail: a declared uniform nobody supplies, a supplied name the program lacks."""
    ctx = session.frame.ctx
    session.frame.gpu.use()
    program = ctx.program(
        vertex_shader="#version 330 core\nuniform vec2 u_offset;\nvoid main() { gl_Position = vec4(u_offset, 0, 1); }",
        fragment_shader="#version 330 core\nuniform vec3 u_tint;\nout vec4 c;\nvoid main() { c = vec4(u_tint, 1); }",
    )
    try:
        assert active_uniforms(program) == {"u_offset", "u_tint"}
        assert handshake(active_uniforms(program), {"u_offset"}, {}) == [
            "u_tint: declared by the program, supplied by nobody"
        ]
        assert handshake(active_uniforms(program), {"u_offset", "u_tint", "u_ks"}, {}) == [
            "u_ks: supplied, not in the program, not optional"
        ]
        assert handshake(active_uniforms(program), {"u_offset", "u_tint", "u_ks"}, FORWARD_OPTIONAL) == []
        # The passes' binder applies the same rule at draw time.
        assert missing(program, {"u_tint": 1, "u_mvp": 2}, FORWARD_OPTIONAL) == ["u_mvp"]
        with pytest.raises(ShaderError, match="declares no uniform u_mvp that the renderer supplies"):
            bind(program, {"u_tint": b"", "u_mvp": b""}, FORWARD_OPTIONAL, "test.vert + test.frag")
        # A user's GLSL may read fewer uniforms than ours: there a missing name is no error.
        assert [
            u.name for u, _ in bind(program, {"u_tint": b"", "u_mvp": b""}, {}, "t", overridden=True)
        ] == ["u_tint"]
        assert [u.name for u, _ in bind(program, {"u_tint": b"", "u_ks": b""}, FORWARD_OPTIONAL, "t")] == [
            "u_tint"
        ]
    finally:
        program.release()


def test_every_optional_name_says_why():
    for table in (FORWARD_OPTIONAL, GEOMETRY_OPTIONAL, LIGHTING_OPTIONAL, OUTLINE_OPTIONAL, POST_OPTIONAL):
        assert all(name.startswith("u_") and len(reason) > 20 for name, reason in table.items())


def test_the_built_ins_of_user_glsl_are_one_list():
    """scene/uniform_values.py's BUILTINS is the list: what a scene may not set, what the passes
    supply (forward.builtin_values), what the handshake lets a program drop, and what
    lib/common.glsl declares, by the type it names."""
    import re

    from lighthouse.frame.uniforms import BUILTINS as DROPPABLE
    from lighthouse.scene.uniform_values import BUILTINS

    scene = resolve(scene_from_text("objects: [{mesh: sphere}]"))
    assert set(forward.builtin_values(scene)) == set(BUILTINS) == set(DROPPABLE)
    common = (Path(__file__).parents[2] / "glsl" / "lib" / "common.glsl").read_text()
    declared = dict((n, t) for t, n in re.findall(r"^uniform (\w+) (u_\w+);", common, re.M))
    assert {n: declared.get(n) for n in BUILTINS} == {n: d.split(":")[0] for n, d in BUILTINS.items()}
