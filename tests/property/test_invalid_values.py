"""Random invalid values give a clean, located SceneError, never another exception; and through the
CLI, exit status 2 with exactly one line on stderr and no traceback.

Each example takes a valid scene, breaks one key (a wrong type, an out-of-range number, an unknown
key, a bad enum value, or a mapping or list replaced by something else), writes it as YAML (block or flow style) and checks the message:
``<file>:<line>:<col>: <key.path>: <what was expected>``, on one line, where

- the key path is the broken key (or, for a list, one of its items; for an unknown key, the key
  itself), and
- line:col is where that key or its value starts in the text, found here independently with
  ``yaml.compose`` (not with lighthouse's own marks).

Reproducible: ``derandomize=True`` (examples derived from the test itself, no random seed).
"""

from __future__ import annotations

import contextlib
import copy
import io
import re
import tempfile
from pathlib import Path

import msgspec
import pytest
import yaml
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from lighthouse.errors import SceneError
from lighthouse.scene import model, resolve, scene_from_text

BASE = {
    "camera": {
        "position": [0.5, 1.0, 4.0],
        "target": [0.0, 0.0, 0.0],
        "up": [0.0, 1.0, 0.0],
        "fov": 45.0,
        "near": 0.1,
        "far": 100.0,
        "projection": "perspective",
    },
    "lights": [
        {
            "type": "point",
            "position": [2.0, 2.0, 3.0],
            "color": [1.0, 1.0, 1.0],
            "intensity": 1.0,
            "attenuation": [1.0, 0.0, 0.0],
        },
        {"type": "directional", "direction": [-1.0, -1.0, -1.0]},
        {
            "type": "spot",
            "position": [0.0, 3.0, 0.0],
            "direction": [0.0, -1.0, 0.0],
            "inner": 15.0,
            "outer": 25.0,
        },
    ],
    "objects": [
        {
            "name": "a",
            "mesh": "sphere",
            "detail": 8,
            "translate": [0.0, 0.0, 0.0],
            "rotate": [0.0, 0.0, 0.0],
            "scale": 1.0,
            "material": {"color": [0.8, 0.3, 0.2], "ka": 0.1, "kd": 0.7, "ks": 0.5, "shininess": 32.0},
            "shading": {"model": "phong"},
        }
    ],
    "shading": {
        "model": "blinn-phong",
        "precision": "fragment",
        "space": "world",
        "blinn_exponent": 4.0,
        "two_sided": True,
        "renormalize": True,
    },
    "render": {"size": [32, 32], "samples": 1, "background": [0.0, 0.0, 0.0, 0.0]},
}

# Every key broken here, by kind. Ranges: the invalid side of each documented bound.
NEG = st.floats(-1e6, -1e-6)
NON_POS = st.one_of(st.just(0.0), NEG)
NUMBER_KEYS = {
    ("camera", "fov"): st.one_of(NON_POS, st.floats(180.0, 1e6)),
    ("camera", "near"): NON_POS,
    ("camera", "far"): NON_POS,
    ("lights", 0, "intensity"): NEG,
    ("lights", 2, "inner"): st.one_of(NEG, st.floats(90.0, 1e4)),
    ("lights", 2, "outer"): st.one_of(NON_POS, st.floats(90.0, 1e4)),
    ("objects", 0, "scale"): NON_POS,
    ("objects", 0, "material", "ka"): NEG,
    ("objects", 0, "material", "kd"): NEG,
    ("objects", 0, "material", "ks"): NEG,
    ("objects", 0, "material", "shininess"): NEG,
    ("shading", "blinn_exponent"): NON_POS,
}
INT_KEYS = {
    ("objects", 0, "detail"): st.one_of(st.integers(-1000, -1), st.integers(513, 10**6)),
    ("render", "samples"): st.one_of(st.integers(-1000, 0), st.integers(65, 10**6)),
}
VEC3_KEYS = [
    ("camera", "target"),
    ("camera", "up"),
    ("lights", 0, "position"),
    ("lights", 1, "direction"),
    ("objects", 0, "translate"),
    ("objects", 0, "rotate"),
]
COLOR_KEYS = [("lights", 0, "color"), ("lights", 0, "attenuation"), ("objects", 0, "material", "color")]
ENUM_KEYS = {
    ("camera", "projection"): ("perspective", "orthographic"),
    ("lights", 0, "type"): tuple(model.LIGHT_TYPES),
    ("shading", "model"): model.MODELS,
    ("shading", "precision"): model.PRECISIONS,
    ("shading", "space"): model.SPACES,
    ("objects", 0, "shading", "model"): model.MODELS,
    ("objects", 0, "mesh"): ("sphere", "icosphere", "cube", "plane", "torus", "cylinder", "cone"),
}
BOOL_KEYS = [("shading", "two_sided"), ("shading", "renormalize")]
STRUCTS = {
    (): model.Scene,
    ("camera",): model.Camera,
    ("lights", 0): model.LIGHT_TYPES["point"],
    ("objects", 0): model.Object,
    ("objects", 0, "material"): model.Material,
    ("shading",): model.Shading,
    ("objects", 0, "shading"): model.Shading,
    ("render",): model.Render,
}

CONTAINERS = {
    ("camera",): dict,
    ("lights",): list,
    ("lights", 1): dict,
    ("objects",): list,
    ("objects", 0): dict,
    ("objects", 0, "material"): dict,
    ("objects", 0, "shading"): dict,
    ("shading",): dict,
    ("render",): dict,
    ("render", "size"): list,
}

WORD = st.from_regex(r"[a-z][a-z0-9_]{0,10}", fullmatch=True)
TEXT = st.text(
    st.characters(min_codepoint=33, max_codepoint=126, exclude_characters="\\"), min_size=1, max_size=8
)
NOT_A_NUMBER = st.one_of(
    TEXT.filter(lambda s: not _looks_numeric(s)),
    st.booleans(),
    st.lists(st.floats(-10, 10), max_size=2),  # never 3 long: [x, y, z] is a valid scale
    st.dictionaries(WORD, st.integers(0, 3), min_size=1, max_size=2),
)


def _looks_numeric(s: str) -> bool:
    """Whether YAML would read ``s`` back as a number (then it would not be a wrong type)."""
    return not isinstance(yaml.safe_load(yaml.safe_dump(s)), str)


def _fields(struct) -> set[str]:
    names = {f.name for f in msgspec.structs.fields(struct)}
    return names | ({"type"} if struct is model.LIGHT_TYPES["point"] else set())


@st.composite
def breakage(draw):
    """(the broken scene data, the key path broken, whether the key itself is the culprit)."""
    data = copy.deepcopy(BASE)
    kind = draw(st.sampled_from(["number", "int", "vec3", "color", "enum", "bool", "unknown", "container"]))
    if kind == "container":  # a mapping or list replaced by something else
        path = draw(st.sampled_from(sorted(CONTAINERS, key=str)))
        text = TEXT.filter(lambda s: yaml.safe_load(yaml.safe_dump(s)) is not None)
        scalar = st.one_of(st.integers(), text)
        other = st.lists(st.integers(0, 3), max_size=2) if CONTAINERS[path] is dict else st.just({"x": 1})
        _at(data, path[:-1])[path[-1]] = draw(st.one_of(scalar, other))
        return data, path, False
    if kind == "unknown":
        where = draw(st.sampled_from(sorted(STRUCTS, key=str)))
        key = draw(WORD.filter(lambda k: k not in _fields(STRUCTS[where])))
        _at(data, where)[key] = draw(st.one_of(st.integers(), TEXT, st.booleans()))
        return data, where + (key,), True
    if kind == "number":
        path = draw(st.sampled_from(sorted(NUMBER_KEYS, key=str)))
        value = draw(st.one_of(NUMBER_KEYS[path], NOT_A_NUMBER, st.none()))
    elif kind == "int":
        path = draw(st.sampled_from(sorted(INT_KEYS, key=str)))
        fractional = st.floats(-1e3, 1e3).filter(lambda x: x != int(x))
        value = draw(st.one_of(INT_KEYS[path], fractional, st.lists(st.integers(0, 9), max_size=2)))
    elif kind == "vec3":
        path = draw(st.sampled_from(VEC3_KEYS))
        value = draw(
            st.one_of(
                st.floats(-10, 10),
                TEXT,
                st.lists(st.floats(-10, 10), max_size=2),
                st.lists(st.floats(-10, 10), min_size=4, max_size=5),
                st.lists(st.floats(-10, 10), min_size=2, max_size=2).map(lambda v: [*v, "x"]),
            )
        )
    elif kind == "color":
        path = draw(st.sampled_from(COLOR_KEYS))
        value = draw(st.tuples(NEG, st.floats(0, 1), st.floats(0, 1)).map(lambda t: list(t)))
        value = draw(st.permutations(value)) if draw(st.booleans()) else value
    elif kind == "enum":
        path = draw(st.sampled_from(sorted(ENUM_KEYS, key=str)))
        value = draw(
            st.one_of(
                WORD.filter(
                    lambda w: w not in ENUM_KEYS[path] and not w.endswith(("obj", "ply", "stl", "off", "glb"))
                ),
                st.integers(),
                st.lists(st.integers(0, 3), max_size=2),
            )
        )
    else:
        path = draw(st.sampled_from(BOOL_KEYS))
        value = draw(
            st.one_of(st.integers(), TEXT.filter(lambda s: s not in ("true", "false")), st.floats(0, 1))
        )
    _at(data, path[:-1])[path[-1]] = value
    return data, path, False


def _at(data, path):
    for part in path:
        data = data[part]
    return data


def _marks(text: str) -> dict[tuple, set[tuple[int, int]]]:
    """Key path -> the (line, col) where its key and its value start, from yaml.compose."""
    out: dict[tuple, set[tuple[int, int]]] = {}

    def walk(node, path):
        out.setdefault(path, set()).add((node.start_mark.line + 1, node.start_mark.column + 1))
        if isinstance(node, yaml.MappingNode):
            for k, v in node.value:
                out.setdefault(path + (k.value,), set()).add((k.start_mark.line + 1, k.start_mark.column + 1))
                walk(v, path + (k.value,))
        elif isinstance(node, yaml.SequenceNode):
            for i, v in enumerate(node.value):
                walk(v, path + (i,))

    walk(yaml.compose(text), ())
    return out


LOCATED = re.compile(
    r"^(?P<file>.+?):(?P<line>\d+):(?P<col>\d+): "
    r"(?P<path>[A-Za-z_]\w*(?:\[\d+\]|\.[A-Za-z_]\w*)*): (?P<what>\S.*)$"
)


def _parse_path(text: str) -> tuple:
    return tuple(int(i) if i else k for k, i in re.findall(r"([A-Za-z_]\w*)|\[(\d+)\]", text))


def _check_located(message: str, file: str, text: str, broken: tuple, exact: bool) -> None:
    assert "\n" not in message, message
    m = LOCATED.match(message)
    assert m, f"not 'file:line:col: key.path: ...': {message!r}"
    assert m.group("file") == file, message
    path = _parse_path(m.group("path"))
    if exact:
        assert path == broken, message
    else:
        assert path[: len(broken)] == broken, (message, broken)  # the key, or an item of its list
    assert (int(m.group("line")), int(m.group("col"))) in _marks(text).get(path, set()), (message, text)


def test_the_base_scene_is_valid():
    scene = resolve(scene_from_text(yaml.safe_dump(BASE)))
    assert len(scene.nodes) == 1 and len(scene.lights) == 3


@settings(
    max_examples=60,
    deadline=None,
    derandomize=True,
    database=None,  # nothing written to .hypothesis/: derandomized runs need no example store
    suppress_health_check=[HealthCheck.too_slow, HealthCheck.filter_too_much],
)
@given(broken=breakage(), flow=st.sampled_from([False, True, None]))
def test_invalid_values_raise_a_located_scene_error(broken, flow):
    data, path, exact = broken
    text = yaml.safe_dump(data, default_flow_style=flow, sort_keys=False)
    with pytest.raises(SceneError) as info:
        resolve(scene_from_text(text, name="broken.yaml"))
    _check_located(str(info.value), "broken.yaml", text, path, exact)


@settings(
    max_examples=30,
    deadline=None,
    derandomize=True,
    database=None,  # nothing written to .hypothesis/: derandomized runs need no example store
    suppress_health_check=[HealthCheck.too_slow, HealthCheck.filter_too_much],
)
@given(broken=breakage())
def test_invalid_values_through_the_cli_exit_2_with_one_line(broken):
    from lighthouse.cli import main

    data, path, exact = broken
    text = yaml.safe_dump(data, sort_keys=False)
    with tempfile.TemporaryDirectory() as tmp:
        scene_file = Path(tmp) / "broken.yaml"
        scene_file.write_text(text)
        out_file = Path(tmp) / "out.png"
        err, out = io.StringIO(), io.StringIO()
        with (
            contextlib.redirect_stderr(err),
            contextlib.redirect_stdout(out),
            pytest.raises(SystemExit) as exit_info,
        ):
            main(["render", str(scene_file), "-o", str(out_file)])
        assert not out_file.exists()
    assert exit_info.value.code == 2, err.getvalue()
    lines = err.getvalue().splitlines()
    assert len(lines) == 1, lines
    assert "Traceback" not in err.getvalue() and out.getvalue() == ""
    assert lines[0].startswith("error: "), lines
    _check_located(lines[0].removeprefix("error: "), str(scene_file), text, path, exact)


@pytest.mark.parametrize("objects", ["1", "2.5", "true"])
def test_objects_as_a_number_is_a_located_scene_error(objects):
    """Found by the property test above (and fixed). Measured before: TypeError "'int' object is not
    iterable" (float, bool alike); through the CLI "internal error: TypeError: ..." and exit 1, not 2."""
    text = f"objects: {objects}\nshading: {{model: phong}}\n"
    try:
        scene_from_text(text, name="broken.yaml")
    except SceneError as exc:
        _check_located(str(exc), "broken.yaml", text, ("objects",), exact=True)
        return
    except Exception as exc:
        raise AssertionError(f"{type(exc).__name__}: {exc}") from None
    raise AssertionError("accepted")
