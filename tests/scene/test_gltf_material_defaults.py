"""A glTF material's defaults where the file leaves a field out, as glTF 2.0 (5.19, 5.22, 5.26)
gives them: metallic and roughness factors 1, base colour factor (1, 1, 1, 1) so alpha 1, alpha
mode OPAQUE with cutoff 0.5, single-sided; and a sampler's nearest minification filters (each of
the three that read the nearest texel) listed as drawn linear."""

from __future__ import annotations

import pytest

from lighthouse.scene.gltf_read import material

TEXTURED = {"textures": [{"source": 0, "sampler": 0}], "images": [{"uri": "t.png"}]}


def doc(m: dict, sampler: dict | None = None) -> dict:
    d = {"materials": [m]}
    if sampler is not None:
        d.update(TEXTURED, samplers=[sampler])
    return d


def test_an_empty_material_has_the_specs_defaults():
    got = material(doc({}), 0)
    assert (got.color, got.metallic, got.roughness) == ((1.0, 1.0, 1.0), 1.0, 1.0)
    assert got.alpha == (1.0, "opaque", 0.5) and got.double_sided is False and got.texture is None


@pytest.mark.parametrize(
    ("pbr", "metallic", "roughness"),
    [({"metallicFactor": 0.25}, 0.25, 1.0), ({"roughnessFactor": 0.25}, 1.0, 0.25)],
)
def test_one_factor_given_leaves_the_other_at_one(pbr, metallic, roughness):
    got = material(doc({"pbrMetallicRoughness": pbr}), 0)
    assert (got.metallic, got.roughness) == (metallic, roughness)


def test_the_colour_factors_fourth_component_is_alpha():
    got = material(doc({"pbrMetallicRoughness": {"baseColorFactor": [0.5, 0.25, 0.125, 0.75]}}), 0)
    assert got.color == (0.5, 0.25, 0.125) and got.alpha[0] == 0.75


@pytest.mark.parametrize(
    ("sampler", "mag", "min_"),
    [
        ({}, "linear", "linear-mipmap-linear"),  # none named: trilinear, the implementation's choice
        ({"magFilter": 9728}, "nearest", "linear-mipmap-linear"),
        ({"minFilter": 9728}, "linear", "nearest"),
        ({"minFilter": 9729}, "linear", "linear"),
        ({"minFilter": 9984}, "linear", "nearest-mipmap-nearest"),
        ({"minFilter": 9985}, "linear", "linear-mipmap-nearest"),
        ({"magFilter": 9729, "minFilter": 9986}, "linear", "nearest-mipmap-linear"),
        ({"minFilter": 9987}, "linear", "linear-mipmap-linear"),
    ],
)
def test_each_filter_is_read_and_drawn_not_listed(sampler, mag, min_):
    m = {"pbrMetallicRoughness": {"baseColorTexture": {"index": 0}}}
    got = material(doc(m, sampler), 0)
    assert (got.texture[1].mag, got.texture[1].min) == (mag, min_)
    assert got.unused == ()


@pytest.mark.parametrize(
    ("sampler", "wrap"),
    [
        ({}, ("repeat", "repeat")),  # the spec's default on both axes
        ({"wrapT": 33071}, ("repeat", "clamp")),
        ({"wrapS": 33071}, ("clamp", "repeat")),
        ({"wrapS": 33648, "wrapT": 33071}, ("mirror", "clamp")),
        ({"wrapT": 33648}, ("repeat", "mirror")),
    ],
)
def test_each_axis_keeps_its_own_wrap(sampler, wrap):
    m = {"pbrMetallicRoughness": {"baseColorTexture": {"index": 0}}}
    assert material(doc(m, sampler), 0).texture[1].wrap == wrap
