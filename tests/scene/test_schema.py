"""The scene file's JSON Schema (``lighthouse schema``, docs/scene.schema.json): the committed copy is
the command's output; it is a self-contained draft 2020-12 schema whose every key has a description
and (unless required) a default; every example scene, and a scene giving every key a value, is valid;
and the invalid-scene corpus is rejected wherever the error is one a schema can state. Each invalid
case is classified below, so a new one must be too.

Scenes are read with the loader's own YAML reader (YAML 1.2 numbers such as 1e-4, as editors read
them). Each check runs under draft 2020-12 and under draft-07, the reading of the YAML extension of
VS Code (which ignores ``prefixItems`` and reads ``items: false`` as "no items")."""

from __future__ import annotations

import json
import re
from pathlib import Path
from typing import Any

import jsonschema
import pytest

from lighthouse.cli import main
from lighthouse.errors import SceneError
from lighthouse.scene import scene_from_text
from lighthouse.scene.schema import DRAFT, SCHEMA_ID, scene_schema, schema_text
from lighthouse.scene.source import parse_yaml

ROOT = Path(__file__).parents[2]
DOCS_COPY = ROOT / "docs" / "scene.schema.json"
EXAMPLES = sorted((ROOT / "scenes").glob("*.yaml"))
INVALID = sorted((Path(__file__).parent / "invalid").glob("*.yaml"))
MODELINE = "# yaml-language-server: $schema=../docs/scene.schema.json"
SCHEMA = scene_schema()
VALIDATORS = [jsonschema.Draft202012Validator(SCHEMA), jsonschema.Draft7Validator(SCHEMA)]

# Invalid cases the schema rejects, with the rule that says it.
REJECTED = {
    "bad_background": "minItems",
    "bad_light_type": "the tag's enum (no branch of lights[] matches)",
    "rect_size_zero": "exclusiveMinimum",
    "disk_radius_negative": "exclusiveMinimum",
    "bad_model": "enum",
    "bad_object_precision": "enum",
    "empty_objects": "minItems",
    "fov_too_wide": "exclusiveMaximum",
    "fov_zero": "exclusiveMinimum",
    "near_zero": "exclusiveMinimum",
    "negative_intensity": "minimum",
    "no_objects": "required",
    "not_a_mapping": "type: object",
    "short_vector": "minItems",
    "unknown_key": "additionalProperties: false",
    "hull_outline_with_sigma": "additionalProperties: false (of the hull branch, the tagless one)",
    "hull_outline_low_above_high": "additionalProperties: false (low and high are canny's alone)",
    "wireframe_outline_with_units": "additionalProperties: false (of the wireframe branch)",
    "unknown_top_key": "additionalProperties: false",
    "wrong_type": "type: number",
    "uniform_bad_value": "maxItems (of the vector branch)",
    "bad_normals": "enum",
    "crease_angle_too_wide": "maximum",
    "shadow_bad_filter": "enum (of the shadow mapping's branch)",
}
# Invalid cases whose data the schema accepts, with why it cannot say what is wrong.
ACCEPTED = {
    "shadow_even_kernel": "an odd integer (validate.py): JSON Schema has multipleOf, not odd",
    "shadow_too_many_views": "a count across the lights (validate.py)",
    "albedo_without_uvs": "a mesh file's contents (no UVs)",
    "animate_keys_unsorted": "cross-key: the keys' t ascend (animation.py)",
    "animate_mesh_file": "a key path's meaning: one that cannot change between frames (animation.py)",
    "animate_value_invalid": "a value's type is its animated key's, which the path names (animation.py)",
    "animate_without_time": "cross-key: animate needs time (animation.py)",
    "camera_target_is_position": "cross-key: target != position (validate.py)",
    "canny_low_above_high": "cross-key: low <= high (validate.py)",
    "cel_specular_not_cel": "cross-key: a key the shading model does not read (validate.py)",
    "cyclic_parents": "references between objects",
    "detail_too_fine": "cross-key: the limit depends on the mesh (resolver)",
    "duplicate_names": "uniqueness of one key across the objects",
    "inner_beyond_outer": "cross-key: inner <= outer (validate.py)",
    "mesh_without_faces": "a mesh file's contents",
    "missing_albedo_map": "a missing file",
    "missing_mesh_file": "a missing file",
    "missing_ramp_image": "a missing file",
    "near_beyond_far": "cross-key: near < far (validate.py)",
    "post_outline_on_object": "context: a frame outline written per object (validate.py)",
    "ramp_stops_descending": "order within a list",
    "samples_too_many": "the GL context's limit (64 is the model's)",
    "size_beyond_limit": "the GL context's limit",
    "two_ramps": "cross-key: at most one of steps, stops, image (validate.py, not the model)",
    "unknown_parent": "references between objects",
    "unknown_primitive": "mesh is any string: a primitive's name or a file",
    "unreadable_mesh_file": "a mesh file's contents",
    "up_parallel": "cross-key: up against the view direction",
    "zero_attenuation": "not all three zero (validate.py)",
    "zero_direction": "non-zero length (validate.py)",
    "zero_scale": "each scale > 0: validate.py, as msgspec 0.23 cannot constrain Scale's union",
    "zero_spot_direction": "non-zero length (validate.py)",
    "disk_zero_direction": "non-zero length (validate.py)",
    "rect_up_parallel": "cross-key: up against the light's direction (validate.py)",
    "area_samples_not_square": "a square count (validate.py)",
    "gltf_without_bin": "a mesh file's contents (its buffer file is missing)",
    "truncated_glb": "a mesh file's contents",
    "normals_file_without_normals": "a mesh file's contents (normals: file on a file without normals)",
    "unknown_part": "a mesh file's contents (the file's part names)",
    "unsupported_mesh_format": "mesh is any string: a primitive's name or a file",
    "custom_glsl_missing": "a missing file",
    "custom_without_glsl": "cross-key: custom needs shading.glsl (validate.py)",
    "glsl_not_custom": "cross-key: a key the shading model does not read (validate.py)",
    "uniform_missing": "the GLSL's declarations (uniforms are typed by the program)",
    "uniform_undeclared": "the GLSL's declarations",
    "uniform_wrong_type": "the GLSL's declarations (the value's shape against the uniform's type)",
    "uniform_without_user_glsl": "the GLSL's declarations",
    "parts_on_primitive": "cross-key: parts against the kind of mesh, any string (validate.py)",
    "rect_light_too_large": "a bound the shaders' float32 products set, beyond float32 numbers (validate.py)",
}
# Invalid cases the loader's YAML reader rejects before any schema sees data.
NOT_DATA = {
    "duplicate_key": "a duplicate mapping key",
    "infinite_position": "a non-finite number (JSON has none, so no schema keyword excludes one)",
    "non_finite": "a non-finite number (NaN fails no comparison either)",
    "unsafe_tag": "a YAML tag other than plain data",
    "yaml_syntax": "YAML syntax",
}

# One valid value of every key (each struct's keys somewhere; the coverage test checks it).
FULL = """
name: every key
camera: {position: [0, 1, 6], target: [0, 0, 0], up: [0, 1, 0], fov: 40, near: 0.5, far: 50,
         projection: orthographic, height: 4, parent: rig}
lights:
  - {type: point, color: [1, 0.9, 0.8], intensity: 2, parent: rig, position: [2, 2, 3], attenuation: [1, 0.1, 0.01],
     range: 8, shadow: true}
  - {type: directional, color: [1, 1, 1], intensity: 0.5, parent: null, direction: [-1, -1, -1],
     shadow: {filter: pcf, kernel: 5, resolution: 1024, bias: 0.5, slope_bias: 1, normal_offset: 1,
              cascades: 2, cascade_split: 0.8}}
  - {type: spot, color: [1, 1, 1], intensity: 1, parent: ball, position: [0, 3, 0], direction: [0, -1, 0], inner: 10, outer: 20,
     attenuation: [1, 0, 0], range: 5, shadow: false}
  - {type: rect, color: [1, 1, 1], intensity: 1, parent: rig, position: [0, 2, 0], direction: [0, -1, 0], up: [0, 0, -1],
     size: [1, 0.5]}
  - {type: disk, color: [1, 1, 1], intensity: 1, parent: null, position: [0, 2, 1], direction: [0, -1, 0], up: [0, 0, 1],
     radius: 0.3}
objects:
  - {name: rig, mesh: null, rotate: [0, 30, 0]}
  - name: ball
    mesh: sphere
    detail: auto
    auto_tolerance: 0.5
    parent: rig
    translate: [1, 0, 0]
    rotate: [0, 0, 10]
    scale: [1, 2, 1]
    material: {color: [0.8, 0.2, 0.2], ka: 0.1, kd: 0.7, ks: 0.4, shininess: 16, metallic: 0.2, roughness: 0.7, emissive: [0, 0, 0.1],
               alpha: 0.9, alpha_mode: mask, alpha_cutoff: 0.4, double_sided: false,
               albedo_map: textures/checker.png, albedo_wrap: clamp}
    shading: {model: cel, ramp: {stops: [[0, 0.2], [0.5, 1]]}, area_method: sampled, area_samples: 64}
    outline: {method: hull, color: [0, 0, 0], width: 0.05, units: world}
    normals: smooth
    crease_angle: 45
  - name: pot
    mesh: meshes/teapot.obj
    detail: 2
    scale: 0.5
    parts: {spout: {material: {color: [0.2, 0.2, 0.8]}}}
    shading: {model: cel, ramp: {image: ramps/warm.png}}
    outline: {method: wireframe, color: [0.1, 0.1, 0.1], width: 1}
  - {name: plain, mesh: cube, outline: {method: none}, shading: {model: custom, glsl: custom_rim.glsl},
     uniforms: {u_rim_power: 2}}
shading:
  model: cel-gooch
  precision: vertex
  space: eye
  blinn_exponent: 2
  two_sided: false
  renormalize: false
  ramp: {steps: 3}
  cel_method: branches
  cel_specular: 0.9
  gooch: {cool: [0, 0, 0.6], warm: [0.6, 0.6, 0], b: 0.3, y: 0.5, alpha: 0.1, beta: 0.5, reserialize: false}
outline: {method: canny, color: [0, 0, 0], width: 2, source: depth, sigma: 1.5, low: 0.1, high: 0.2,
          iterations: 64}
render: {size: [64, 48], samples: 1, background: [0.1, 0.1, 0.1, 0.5], format: exr, encoding: linear, gbuffer: oct16-depth,
         png_compression: 9}
time: {fps: 12, duration: 1, frames: null}
animate:
  - {key: objects.ball.translate, keys: [[0, [1, 0, 0]], [1, [1, 1, 0]]], ease: smooth}
shaders: glsl_overrides
uniforms: {u_tint: [1, 0.5, 0.25], u_on: true, u_count: 3, u_map: textures/checker.png}
"""
# One scene has one frame outline: the other post-process method's keys, in a scene of their own.
FULL_SOBEL = """
objects: [{mesh: sphere}]
outline: {method: sobel, color: [1, 1, 1], width: 3, depth_threshold: 0.2, normal_threshold: 1.5}
"""


def read(path: Path) -> Any:
    return parse_yaml(path.read_text(), path.name)[0]


def valid_for(node: dict, data: Any) -> bool:
    """Whether ``data`` is valid for one node of the schema (its references resolved in the schema)."""
    return jsonschema.Draft202012Validator({"$defs": SCHEMA["$defs"], **node}).is_valid(data)


def errors(data: Any) -> list[list[jsonschema.ValidationError]]:
    """The schema's errors under each reading (2020-12, draft-07)."""
    return [list(v.iter_errors(data)) for v in VALIDATORS]


def test_the_committed_copy_is_the_command_output(capsys, tmp_path):
    with pytest.raises(SystemExit) as exc:
        main(["schema"])
    out, err = capsys.readouterr()
    assert exc.value.code == 0 and err == ""
    assert out == DOCS_COPY.read_text(encoding="utf-8") == schema_text(), "run: make schema"
    target = tmp_path / "sub" / "scene.schema.json"
    with pytest.raises(SystemExit) as exc:
        main(["schema", "-o", str(target)])
    out, _ = capsys.readouterr()
    assert exc.value.code == 0 and out == f"{target}\n"
    assert target.read_text(encoding="utf-8") == schema_text()
    assert [p.name for p in target.parent.iterdir()] == ["scene.schema.json"]  # no temporary left


def test_a_failed_write_is_one_line_and_status_1(capsys, tmp_path):
    (tmp_path / "file").write_text("")
    with pytest.raises(SystemExit) as exc:
        main(["schema", "-o", str(tmp_path / "file" / "scene.schema.json")])
    out, err = capsys.readouterr()
    assert exc.value.code == 1 and out == ""
    assert len(err.splitlines()) == 1 and err.startswith("error: cannot write ")


def _nodes(node: Any):
    if isinstance(node, dict):
        yield node
        for v in node.values():
            yield from _nodes(v)
    elif isinstance(node, list):
        for v in node:
            yield from _nodes(v)


def test_a_self_contained_draft_2020_12_schema():
    jsonschema.Draft202012Validator.check_schema(SCHEMA)
    jsonschema.Draft7Validator.check_schema(SCHEMA)
    assert SCHEMA["$schema"] == DRAFT == "https://json-schema.org/draft/2020-12/schema"
    assert SCHEMA["$id"] == SCHEMA_ID and SCHEMA["title"] and SCHEMA["description"]
    refs = [n["$ref"] for n in _nodes(SCHEMA) if "$ref" in n]
    assert refs and all(r.startswith("#/$defs/") and r[len("#/$defs/") :] in SCHEMA["$defs"] for r in refs)
    assert not any("discriminator" in n for n in _nodes(SCHEMA))  # OpenAPI's, no JSON Schema keyword
    # No "items: false" (draft-07 readers: no items at all), and prefixItems only where the items
    # differ (a tuple of one item type is said with "items"; animate's keys, [t, value], differ).
    assert not any(n.get("items") is False for n in _nodes(SCHEMA))
    prefixed = [n["prefixItems"] for n in _nodes(SCHEMA) if "prefixItems" in n]
    assert prefixed == [[{"type": "number"}, {}]]


def _properties():
    """(where, key, its schema, required) of every key of the root and of every definition."""
    for where, node in [("", SCHEMA), *SCHEMA["$defs"].items()]:
        for key, prop in node.get("properties", {}).items():
            yield where, key, prop, key in node.get("required", ())


def test_every_key_has_a_description_and_every_optional_key_a_default():
    props = list(_properties())
    assert len(props) > 80
    assert [(w, k) for w, k, p, _ in props if not p.get("description")] == []
    assert [(w, k) for w, k, p, required in props if not required and "default" not in p] == []
    for _, _, prop, required in props:  # each default is valid for its key
        if not required:
            assert valid_for(prop, prop["default"]), prop
    assert SCHEMA["$defs"]["Render"]["properties"]["background"]["default"] == [0.0, 0.0, 0.0]  # a factory's
    assert SCHEMA["$defs"]["SpotLight"]["properties"]["type"]["enum"] == ["spot"]
    assert (
        "point, directional, spot, rect or disk"
        in SCHEMA["$defs"]["SpotLight"]["properties"]["type"]["description"]
    )


@pytest.mark.parametrize("path", EXAMPLES, ids=[p.stem for p in EXAMPLES])
def test_every_example_scene_names_the_schema_and_is_valid(path):
    lines = path.read_text().splitlines()
    assert lines[0] == MODELINE and lines[1].startswith("# "), "the modeline, then the scene's own comment"
    assert errors(read(path)) == [[], []]


def _covered(data: Any, node: dict, where: str, seen: set[tuple[str, str]]) -> None:
    """Record (definition, key) of every key ``data`` gives a value, following the schema."""
    if "$ref" in node:
        where = node["$ref"].rsplit("/", 1)[1]
        node = SCHEMA["$defs"][where]
    for branch in node.get("anyOf", ()):
        if valid_for(branch, data):
            _covered(data, branch, where, seen)
    if isinstance(data, dict):
        for key, value in data.items():
            if key in node.get("properties", {}):
                seen.add((where, key))
                _covered(value, node["properties"][key], where, seen)
            elif isinstance(node.get("additionalProperties"), dict):
                _covered(value, node["additionalProperties"], where, seen)
    if isinstance(data, list) and isinstance(node.get("items"), dict):
        for item in data:
            _covered(item, node["items"], where, seen)


def test_a_scene_with_a_value_for_every_key_is_valid(monkeypatch):
    seen: set[tuple[str, str]] = set()
    monkeypatch.chdir(ROOT / "scenes")  # the loader agrees: the schema is not stricter than the model
    for text in (FULL, FULL_SOBEL):
        data = parse_yaml(text, "full.yaml")[0]
        assert errors(data) == [[], []]
        _covered(data, SCHEMA, "", seen)
        scene_from_text(text, "full.yaml")
    assert sorted({(w, k) for w, k, _, _ in _properties()} - seen) == [], "give FULL a value of these keys"


def test_an_outline_without_method_is_a_hull_to_the_schema_too():
    """The loader inserts method: hull; the schema's hull branch alone takes a tagless outline."""
    tagless = {"objects": [{}], "outline": {"width": 3, "units": "world"}}
    assert errors(tagless) == [[], []]
    for outline in ({"sigma": 2}, {"method": "hull", "sigma": 2}, {"method": "sobel", "units": "world"}):
        assert all(found for found in errors({"objects": [{}], "outline": outline})), outline


def test_every_invalid_case_is_classified():
    names = {p.stem for p in INVALID}
    assert not (REJECTED.keys() & ACCEPTED.keys() or REJECTED.keys() & NOT_DATA.keys())
    assert not ACCEPTED.keys() & NOT_DATA.keys()
    assert sorted(names - (REJECTED.keys() | ACCEPTED.keys() | NOT_DATA.keys())) == [], "classify new cases"
    assert sorted((REJECTED.keys() | ACCEPTED.keys() | NOT_DATA.keys()) - names) == [], "cases gone"


def _error_path(case: Path) -> tuple:
    """The key path of the case's expected error (its header): ``lights[0].type`` -> ('lights', 0, 'type')."""
    header = case.read_text().splitlines()[0]
    m = re.match(r"# error: [^:]+:\d+:\d+: ([\w.\[\]]+): ", header)
    parts = re.findall(r"\[(\d+)\]|([^.\[\]]+)", m.group(1)) if m else []
    return tuple(int(i) if i else key for i, key in parts)


@pytest.mark.parametrize("case", [c for c in INVALID if c.stem in REJECTED], ids=lambda c: c.stem)
def test_the_schema_rejects_what_it_can_state(case):
    """Rejected under both readings, with an error at the expected key or one that holds it."""
    want = _error_path(case)
    for found in errors(read(case)):
        assert found, f"{case.stem}: accepted, expected to fail by {REJECTED[case.stem]}"
        paths = [tuple(e.absolute_path) for e in found]
        assert any(want[: len(p)] == p for p in paths), (want, paths)


@pytest.mark.parametrize("case", [c for c in INVALID if c.stem in ACCEPTED], ids=lambda c: c.stem)
def test_the_schema_accepts_what_it_cannot_state(case):
    """So the classification stays true: a case the schema starts to reject moves to REJECTED."""
    assert errors(read(case)) == [[], []], f"{case.stem} is rejected now: move it to REJECTED"


@pytest.mark.parametrize("case", [c for c in INVALID if c.stem in NOT_DATA], ids=lambda c: c.stem)
def test_the_yaml_reader_rejects_what_is_not_data(case):
    with pytest.raises(SceneError):
        read(case)


def test_docs_copy_is_json_an_editor_can_read():
    assert json.loads(DOCS_COPY.read_text(encoding="utf-8")) == SCHEMA
