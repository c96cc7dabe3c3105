"""The shading-model table (lighthouse/scene/shading_models.py) against what the renderer does.

The drift guard: for every model and every model-dependent key, a key the table says the model
reads changes the render (or the program's features); one it says the model ignores is refused
when written (an owned key) or leaves the render bit for bit the same (a shared key). Each key the
band needs is read only with the band. Then the table's other readers: MODELS, the features, the
GLSL chunks, --explain; and cel-gooch's specular band against the exact reference."""

from __future__ import annotations

import copy
from pathlib import Path

import numpy as np
import pytest
import yaml

from lighthouse.errors import SceneError
from lighthouse.exact.scene import reference_image
from lighthouse.frame.explain import explain
from lighthouse.scene import model, resolve, scene_from_text
from lighthouse.scene.shading_models import KEYS, TABLE, readers
from lighthouse.shaders import program_features
from tests.helpers import STEP, assert_close, covered

GLSL = Path(__file__).parents[2] / "glsl"
# Custom models: a Blinn-Phong of the user's reading every material uniform, and another file.
CUSTOM = Path(__file__).parents[1] / "render" / "data"

# A changed value for every model-dependent key: a key added to KEYS without one fails here.
CHANGED = {
    "material.ka": 0.4,
    "material.kd": 0.3,
    "material.ks": 1.0,
    "material.shininess": 4.0,
    "material.metallic": 1.0,
    "material.roughness": 0.9,
    "shading.blinn_exponent": 1.0,
    "shading.cel_method": "branches",
    "shading.ramp": {"steps": 5},
    "shading.cel_specular": 0.8,
    "shading.gooch": {"cool": [0.0, 0.6, 0.2]},
    "shading.glsl": str(CUSTOM / "custom_lambert.glsl"),
}
BAND = 0.5  # the base scene's cel_specular for the models with the band: (N.H)^16 >= 0.5, ~17 degrees


def base(name: str, band: bool = True) -> dict:
    """A lit sphere showing every part a model has: terminator, bands, highlight (viewed from +z)."""
    shading: dict = {"model": name, "blinn_exponent": 2.0}
    m = TABLE[name]
    if m.ramp:
        shading["ramp"] = {"steps": 3}
    if m.specular == "band" and band:
        shading["cel_specular"] = BAND
    if m.custom:
        shading["glsl"] = str(CUSTOM / "custom_every_material.glsl")
    return {
        "camera": {"position": [0, 0, 3.5]},
        "lights": [{"type": "directional", "direction": [-1, -1, -1]}],
        "objects": [
            {
                "mesh": "sphere",
                "detail": 32,
                "material": {"color": [0.8, 0.4, 0.3], "ka": 0.1, "kd": 0.7, "ks": 0.5, "shininess": 8.0},
            }
        ],
        "shading": shading,
        "render": {"size": [64, 64], "background": [0, 0, 0, 0]},
    }


def with_key(data: dict, key: str, value) -> dict:
    data = copy.deepcopy(data)
    part, name = key.split(".")
    holder = data["objects"][0]["material"] if part == "material" else data["shading"]
    holder[name] = value
    return data


def load(data: dict):
    return resolve(scene_from_text(yaml.safe_dump(data)))


def look(session, data: dict) -> tuple[np.ndarray, tuple]:
    scene = load(data)
    return np.array(session.render(scene)), program_features(scene, scene.nodes[0]).key


def test_every_model_dependent_key_has_a_changed_value():
    assert set(CHANGED) == set(KEYS)


@pytest.mark.parametrize("name", list(TABLE))
def test_a_key_the_model_reads_changes_its_render_or_its_program(session, name):
    m = TABLE[name]
    image, features = look(session, base(name))
    for key in sorted(m.reads):
        other, other_features = look(session, with_key(base(name), key, CHANGED[key]))
        changed = int((np.abs(other - image).max(-1) > 2 * STEP).sum())
        assert changed > 10 or other_features != features, f"{name} reads {key}, but it changed nothing"


@pytest.mark.parametrize("name", list(TABLE))
def test_a_key_read_under_a_condition_is_ignored_without_it(session, name):
    m = TABLE[name]
    conditional = [k for k in sorted(m.reads) if m.condition(k) is not None]
    assert bool(conditional) == (m.specular == "band")
    image, features = look(session, base(name, band=False))
    for key in conditional:
        other, other_features = look(session, with_key(base(name, band=False), key, CHANGED[key]))
        assert other_features == features, key
        np.testing.assert_array_equal(other, image, err_msg=f"{name} without the band read {key}")


@pytest.mark.parametrize("name", list(TABLE))
def test_a_key_the_model_ignores_is_refused_if_owned_and_changes_nothing_if_shared(session, name):
    m = TABLE[name]
    image, features = look(session, base(name))
    for key in sorted(set(KEYS) - m.reads):
        data = with_key(base(name), key, CHANGED[key])
        if KEYS[key].owned:
            users = " and ".join(readers(key))
            with pytest.raises(SceneError, match=rf"{key}: applies to {users} shading, not {name}$"):
                load(data)
        else:
            other, other_features = look(session, data)
            assert other_features == features, key
            np.testing.assert_array_equal(other, image, err_msg=f"{name} ignores {key}, but it changed")


def test_an_owned_key_is_refused_at_the_object_that_writes_it_and_null_is_no_band():
    data = base("gooch")
    data["objects"][0]["shading"] = {"model": "phong", "ramp": {"steps": 2}}
    with pytest.raises(SceneError, match=r"^<scene>:\d+:\d+: objects\[0\]\.shading\.ramp: applies to cel"):
        load(data)
    # Written through --set as a sub-key, located at the option.
    with pytest.raises(SceneError, match=r"^--set shading.gooch.b: shading\.gooch\.b: applies to gooch and"):
        resolve(scene_from_text(yaml.safe_dump(base("phong")), overrides=["shading.gooch.b=0.1"]))
    load(with_key(base("gooch"), "shading.cel_specular", None))  # null asks for no band: no error


def test_model_names_features_and_chunks_come_from_the_table():
    assert tuple(TABLE) == model.MODELS
    assert model.RAMP_MODELS == ("cel", "cel-gooch")
    for name, m in TABLE.items():
        scene = load(base(name))
        f = program_features(scene, scene.nodes[0])
        assert m.macro in f.defines() and sum(d.startswith("MODEL_") for d in f.defines()) == 1
        assert (f.cel_method is not None) == m.ramp and f.cel_specular == (m.specular == "band")
        assert f.gooch_reserialize == m.gooch  # reserialize is on by default
        text = (GLSL / m.chunk).read_text()
        assert f"#ifdef {m.macro}" in text or f"defined({m.macro})" in text, m.chunk


def test_explain_names_each_models_specular_exponent():
    exponents = {"lambert": None, "phong": 8.0, "blinn-phong": 16.0, "cel": 16.0, "cel-gooch": 16.0}

    def line(name: str) -> str:
        return next(ln for ln in explain(load(base(name))) if ln.startswith("    objects[0]: sphere"))

    for name, e in exponents.items():
        assert (f"specular exponent {e:g}" if e else "no specular") in line(name), line(name)
    assert "a band where it reaches 0.5" in line("cel-gooch")


def test_cel_gooch_adds_cel_specular_band_as_the_reference_does(session):
    """The band over the Gooch blend: k_s * radiance where (N.H)^(b alpha) >= cel_specular."""
    data = base("cel-gooch")
    scene = load(data)
    img = session.render(scene)
    ref = reference_image(scene)
    mask = covered(img, ref.mask)
    # Band edges and ramp edges may flip on pixels where the mesh normal and the exact one straddle
    # an edge (as in tests/render/test_npr.py); elsewhere the two agree within the float rounding.
    assert_close("cel_gooch_band", img, ref.rgba, mask, rmse=1.5 * STEP, frac=0.01)
    plain = reference_image(load(with_key(data, "shading.cel_specular", None)))
    band = mask & (np.abs(ref.rgba[..., :3] - plain.rgba[..., :3]).max(-1) > 0)
    assert band.sum() > 20  # the band is there, and worth k_s = 0.5 of the white light
    np.testing.assert_allclose((ref.rgba - plain.rgba)[band][:, :3], 0.5, atol=1e-6)
    assert np.abs(img[band][:, :3] - ref.rgba[band][:, :3]).mean() < 2 * STEP


@pytest.mark.parametrize("key", ["ka", "kd", "ks"])
def test_a_material_coefficient_names_the_models_that_read_it(key):
    """The key table's text and the capability table say the same (the cel_specular drift came
    from two lists)."""
    import typing

    from lighthouse.scene import model
    from lighthouse.scene.shading_models import readers

    hint = typing.get_type_hints(model.Material, include_extras=True)[key]
    text = next(m.description for m in hint.__metadata__ if getattr(m, "description", None))
    named = text.split("read by ")[1].split(";")[0].rstrip(")").split(", ")
    assert named == list(readers(f"material.{key}")), (text, readers(f"material.{key}"))
