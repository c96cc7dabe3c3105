"""Outlines are a tagged union on ``method``, as lights are on ``type``: each method has only its keys
(a hull has no ``sigma``), an outline without ``method`` is a hull, an object's outline of another
method inherits only the scene's keys its method has, and a comparison over the methods leaves out
of each cell the keys its method has not (the footer says so)."""

from __future__ import annotations

import msgspec
import pytest

from lighthouse.cli.app import App
from lighthouse.cli.compare import scene_sheet
from lighthouse.errors import SceneError
from lighthouse.scene import model, scene_from_text
from lighthouse.scene.keys import key_rows
from lighthouse.scene.vary import footnotes, load_cell

CANNY = (
    "objects: [{mesh: sphere, detail: 8}]\n"
    "outline: {method: canny, color: [1, 0, 0], width: 3, sigma: 2, low: 0.1, high: 0.3, source: depth}\n"
    "render: {size: [32, 24]}\n"
)


def error(text: str) -> str:
    with pytest.raises(SceneError) as exc:
        scene_from_text(text, "s.yaml")
    return str(exc.value)


@pytest.mark.parametrize(
    ("method", "keys"),
    [
        ("hull", ("color", "width", "units")),
        ("wireframe", ("color", "width")),
        ("sobel", ("color", "width", "depth_threshold", "normal_threshold")),
        ("canny", ("color", "width", "source", "sigma", "low", "high", "iterations")),
        ("none", ()),
    ],
)
def test_each_method_has_only_its_keys(method, keys):
    assert model.outline_keys(method) == keys
    cls = model.OUTLINE_TYPES[method]
    assert cls().method == method
    assert msgspec.to_builtins(cls()) == {"method": method, **msgspec.to_builtins(cls())}
    for other in {"units", "sigma", "depth_threshold", "low", "color"} - set(keys):
        with pytest.raises(msgspec.ValidationError, match=f"unknown field `{other}`"):
            msgspec.convert({"method": method, other: 1}, model.Outline)


def test_a_hull_outline_with_sigma_is_an_error_at_the_key():
    text = "objects: [{mesh: sphere}]\noutline: {width: 3, sigma: 1.5}\n"
    assert error(text) == (
        "s.yaml:2:21: outline.sigma: unknown key 'sigma' (hull outlines have: color, width, units)"
    )
    text = "objects: [{mesh: sphere, outline: {method: hull, source: depth}}]\n"
    assert error(text) == (
        "s.yaml:1:50: objects[0].outline.source: unknown key 'source' (hull outlines have: color, width, units)"
    )


def test_low_above_high_is_an_error_of_canny_alone():
    assert error("objects: [{}]\noutline: {method: canny, low: 0.5, high: 0.2}\n") == (
        "s.yaml:2:31: outline.low: low (0.5) must not exceed high (0.2)"
    )
    assert "unknown key 'low' (sobel outlines have: " in error(
        "objects: [{}]\noutline: {method: sobel, low: 0.5, high: 0.2}\n"
    )


def test_suggestions_and_choices_follow_the_method():
    # The did-you-mean comes from the keys of the outline's own method.
    assert error("objects: [{}]\noutline: {method: canny, sigmaa: 2}\n").endswith(
        "unknown key 'sigmaa' (did you mean 'sigma'?)"
    )
    assert error("objects: [{}]\noutline: {method: none, color: [0, 0, 0]}\n").endswith(
        "unknown key 'color' (none outlines have no keys)"
    )
    assert error("objects: [{}]\noutline: {method: cany}\n").endswith(
        "outline.method: 'cany' is not one of hull, wireframe, sobel, canny, none (did you mean 'canny'?)"
    )
    # Lights keep their valid-keys list, picked by their own tag field (type).
    assert error("objects: [{}]\nlights: [{type: directional, positon: [0, 1, 0]}]\n").endswith(
        "unknown key 'positon'; valid keys: color, intensity, parent, direction, shadow"
    )


def test_an_outline_without_method_is_a_hull():
    s = scene_from_text("objects: [{}]\noutline: {width: 0.1, units: world}\n").scene
    assert isinstance(s.outline, model.HullOutline) and s.outline.units == "world"
    assert isinstance(s.objects[0].outline, model.HullOutline) and s.objects[0].outline.width == 0.1


def test_an_object_of_another_method_inherits_only_the_keys_its_method_has():
    s = scene_from_text(
        "objects: [{outline: {method: wireframe}}, {outline: {method: none}}, {outline: {units: pixels}}]\n"
        "outline: {color: [0, 0, 1], width: 0.1, units: world}\n"
    ).scene
    wire, none, hull = (o.outline for o in s.objects)
    assert wire == model.WireframeOutline(color=(0.0, 0.0, 1.0), width=0.1)
    assert none == model.NoOutline()
    assert hull == model.HullOutline(color=(0.0, 0.0, 1.0), width=0.1, units="pixels")
    # A frame outline is not inherited: objects keep none.
    s = scene_from_text(CANNY).scene
    assert isinstance(s.outline, model.CannyOutline) and s.objects[0].outline is None


def test_the_key_rows_mark_each_key_with_its_method():
    rows = {k: d for k, _, d, _ in key_rows()}
    for key in ("outline.sigma (canny)", "outline.units (hull)", "outline.depth_threshold (sobel)"):
        assert key in rows, key
    assert not any(k.startswith(("outline.sigma (hull", "outline.units (canny")) for k in rows)


@pytest.mark.parametrize(
    ("method", "left"),
    [
        ("canny", []),
        ("sobel", ["sigma", "low", "high", "source"]),
        ("hull", ["sigma", "low", "high", "source"]),
        ("wireframe", ["sigma", "low", "high", "source"]),
        ("none", ["color", "width", "sigma", "low", "high", "source"]),
    ],
)
def test_a_cell_of_another_method_leaves_out_the_keys_it_has_not(tmp_path, method, left):
    path = tmp_path / "canny.yaml"
    path.write_text(CANNY)
    file, out = load_cell(path, [("--vary", f"outline.method={method}")])
    # In the order the scene wrote them.
    assert [(o.key, o.by, o.path) for o in out] == [(k, method, f"outline.{k}") for k in left]
    kept = file.scene.outline
    assert kept.method == method
    if "color" in model.outline_keys(method):
        assert kept.color == (1.0, 0.0, 0.0) and kept.width == 3.0  # what the method has is kept
    if method in ("hull", "wireframe"):
        assert file.scene.objects[0].outline == kept  # drawn per object


def test_a_key_no_method_has_is_still_an_error_in_a_cell(tmp_path):
    path = tmp_path / "typo.yaml"
    path.write_text("objects: [{mesh: sphere}]\noutline: {method: canny, sigmaa: 2}\n")
    with pytest.raises(SceneError, match=r"outline.sigmaa: unknown key 'sigmaa' \(hull outlines have: "):
        load_cell(path, [("--vary", "outline.method=hull")])


def test_a_comparison_over_every_method_renders_and_says_what_each_cell_left_out(session, tmp_path):
    path = tmp_path / "canny.yaml"
    path.write_text(CANNY)
    sheet, table = scene_sheet(
        App(), path, ["outline.method=hull,wireframe,sobel,canny"], [], None, None, False, None
    )
    assert len(sheet.grids[0].cells[0]) == 4
    assert table["notes"] == [
        "sigma, low, high and source: not used by hull, wireframe and sobel outlines (left out of 3 cells)"
    ]
    assert [len(c["left_out"]) for c in table["cells"]] == [4, 4, 4, 0]
    assert footnotes([()]) == []
