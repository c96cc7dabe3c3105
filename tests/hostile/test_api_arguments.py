"""Hostile arguments of the Python API (issue #22): every bad value of every argument of every
public function and method is a LighthouseError whose one-line message begins with the argument's
name, raised before any work. "Before any work" is observed, not assumed: the scene handed beside a
bad argument names a mesh file that does not exist (an argument checked after the scene was read
would be hidden behind "cannot read mesh"), and the session's context is still unmade afterwards
(nothing was drawn). A dict scene meets the YAML file's bounds exactly, at the same limits."""

from __future__ import annotations

import json
import math
import pickle
from fractions import Fraction
from pathlib import Path

import numpy as np
import pytest

from lighthouse import api
from lighthouse.api_arguments import shown
from lighthouse.errors import ArgumentError, LighthouseError, RenderError, SceneError
from lighthouse.limits import MAX_SCENE_BYTES, MAX_YAML_DEPTH, MAX_YAML_NODES

ROOT = Path(__file__).parents[2]
UNREADABLE = "objects: [{mesh: no_such_mesh.obj}]\n"  # valid, but resolving it fails
GOOD = "objects: [{mesh: sphere}]\nrender: {size: [8, 8]}\n"
ANIMATED = "time: {fps: 24, duration: 2}\nobjects: [{mesh: sphere}]\nrender: {size: [8, 8]}\n"


def nested(levels: int, leaf=None):
    """``levels`` mappings one inside the other, built without recursion."""
    node = leaf
    for _ in range(levels):
        node = {"a": node}
    return node


def cyclic():
    data = {"objects": [{"mesh": "sphere"}]}
    data["objects"][0]["material"] = data
    return data


# (argument, bad value, a fragment its message must hold after "argument: ")
SCENES = [
    (42, "not int"),
    (b"objects: []", "not bytes"),
    ([{"mesh": "sphere"}], "not list"),
    (None, "not NoneType"),
    (cyclic(), "objects[0].material: holds itself (a cycle)"),
    ({"objects": [{"mesh": "sphere"}], "x": nested(5000)}, f"nested deeper than {MAX_YAML_DEPTH}"),
    ({"x": list(range(MAX_YAML_NODES + 1))}, f"more than {MAX_YAML_NODES} values"),
    ({"x": np.zeros(MAX_YAML_NODES + 1)}, f"more than {MAX_YAML_NODES} values"),
    ({5: 1}, "keys must be strings, got int 5"),
    ({"objects": [{"mesh": "sphere", "scale": math.nan}]}, "objects[0].scale: expected a finite number"),
    ({"objects": [{"mesh": "sphere", "scale": -math.inf}]}, "objects[0].scale: expected a finite number"),
    ({"objects": [{"mesh": "sphere", "scale": np.float32("nan")}]}, "expected a finite number"),
    ({"objects": [{"mesh": "sphere", "scale": 10**5000}]}, "an integer of 16610 bits is beyond float32"),
    ({"objects": [{"mesh": object()}]}, "objects[0].mesh: object <object object"),
    ({"objects": [{"mesh": print}]}, "is not plain data"),
    ({"objects": [{"mesh": "sphere", "translate": {1, 2, 3}}]}, "objects[0].translate: set {1, 2, 3}"),
    ({"objects": [{"mesh": "sphere", "name": "a\x01b"}]}, "objects[0].name: control character #x0001"),
    ({"name": "\ud800"}, "name: control character #xd800"),
    ("x: " + "1" * (MAX_SCENE_BYTES + 1), f"over the limit of {MAX_SCENE_BYTES}"),
    ("a\0b.yaml", "must not contain a NUL character"),
]
SETS = [
    ("shading.model=phong", "not str"),
    (5, "not int 5"),
    ([5], 'each item is a "key=value" string, not 5'),
    ([b"shading.model=phong"], "each item is a"),
    ({5: 1}, "keys are key paths"),
    ({"name=x": "y"}, "'name=x' is not a key path"),
    ({"camera.fov": math.nan}, "camera.fov: expected a finite number, got nan"),
    ({"camera.fov": math.inf}, "camera.fov: expected a finite number, got inf"),
    ({"camera.position": [0, math.nan, 0]}, "camera.position[1]: expected a finite number"),
    ({"camera.fov": 10**5000}, "beyond float32's finite range"),
    ({"name": object()}, "name: object"),
    ({"name": lambda: "x"}, "name: function"),
    ({"name": {1, 2}}, "name: set"),
    ({"name": 1j}, "name: complex"),
    ({"objects[0].material": cyclic()}, "holds itself (a cycle)"),
    ({"objects[0].material": nested(5000)}, f"nested deeper than {MAX_YAML_DEPTH}"),
    ({"a": [0] * (MAX_YAML_NODES // 2), "b": [0] * (MAX_YAML_NODES // 2)}, f"more than {MAX_YAML_NODES}"),
    ({"name": "a\x00"}, "control character #x0000"),
]
SIZES = [
    ("big", "not str 'big'"),
    (256, "not int 256"),
    ((1, 2, 3), "not tuple (1, 2, 3)"),
    ({"w": 8, "h": 8}, "not dict"),
    ((-1, 8), "-1 is below 1"),
    ((8, 0), "0 is below 1"),
    ((math.nan, 8), "not float nan"),
    ((8, math.inf), "not float inf"),
    ((8.5, 8), "not float 8.5"),
    ((True, 8), "not bool True"),
    (("8", 8), "not str '8'"),
    ((10**30, 8), "is above 2147483647"),
    ((8, 10**5000), "an integer of 16610 bits is above 2147483647"),
]
BASE_DIRS = [
    (5, "a folder's path"),
    (b"/tmp", "not bytes"),
    ("a\0b", "must not contain a NUL character"),
    ("{tmp}/missing", "is not an existing folder"),
    ("{tmp}/file.txt", "is not an existing folder"),
]
FRAMES = [
    ("1", "a whole frame number, not str '1'"),
    (1.5, "not float 1.5"),
    (math.nan, "not float nan"),
    (math.inf, "not float inf"),
    (True, "not bool True"),
    ([1], "not list"),
    (10**30, "is above 2147483647 (the shaders' u_frame is 32-bit)"),
    (-(2**31) - 1, "is below -2147483648"),
]
TIMES = [
    ("1s", "a number of seconds, not str '1s'"),
    (math.nan, "nan: expected a finite number of seconds"),
    (math.inf, "inf: expected a finite number of seconds"),
    (-math.inf, "expected a finite number of seconds"),
    (10**400, "an integer of 1329 bits: expected a finite number"),
    (1e39, "expected a finite number of seconds (within float32)"),
    (True, "not bool True"),
    (1j, "not complex"),
    ([1.0], "not list"),
]
ALLOW_READS = [
    (5, "a folder or a list of folders, not int 5"),
    ([5], "a folder's path (a str or a pathlib.Path), not int 5"),
    ([None], "a folder's path (a str or a pathlib.Path), not NoneType None"),
    ("{tmp}/missing", "is not an existing folder"),
    (["{tmp}/file.txt"], "is not an existing folder"),
    (["a\0b"], "must not contain a NUL character"),
]
CASES = (
    [("scene", v, m) for v, m in SCENES]
    + [("set", v, m) for v, m in SETS]
    + [("size", v, m) for v, m in SIZES]
    + [("base_dir", v, m) for v, m in BASE_DIRS]
    + [("frame", v, m) for v, m in FRAMES]
    + [("time", v, m) for v, m in TIMES]
    + [("allow_read", v, m) for v, m in ALLOW_READS]
)
ENTRIES = ["load", "render", "reference", "Session.render", "Session.reference"]
# load reads no file beyond the scene's own: it has no allow_read
PARAMS = [(e, c) for e in ENTRIES for c in CASES if not (e == "load" and c[0] == "allow_read")]


def case_id(case) -> str:
    argument, value, _ = case
    return f"{argument}-{type(value).__name__}-{shown(value)[:24]}"


def placed(value, tmp: Path):
    """A case's value with {tmp} made the test's folder (which holds file.txt)."""
    if isinstance(value, str) and "{tmp}" in value:
        return value.replace("{tmp}", str(tmp))
    if isinstance(value, list) and value and isinstance(value[0], str):
        return [placed(v, tmp) for v in value]
    return value


def work_done(session: api.Session) -> tuple[bool, dict]:
    """Whether the session has made its context, and its program counts: a draw fetches a program
    (program_hits), so equal counts before and after a call mean nothing was drawn."""
    return session._session._frame is not None, dict(session._session.stats)


def call(entry: str, session: api.Session, argument: str, value):
    kwargs = {} if argument == "scene" else {argument: value}
    scene = value if argument == "scene" else UNREADABLE
    if entry == "load":
        return api.load(scene, **kwargs)
    function = {
        "render": api.render,
        "reference": api.reference,
        "Session.render": session.render,
        "Session.reference": session.reference,
    }[entry]
    return function(scene, **kwargs)


def assert_names(exc: BaseException, argument: str, fragment: str) -> None:
    """The error is the API's: a LighthouseError of one line, ``argument: ...`` holding ``fragment``."""
    assert isinstance(exc, LighthouseError), f"{type(exc).__name__}: {exc}"
    text = str(exc)
    assert text.startswith(f"{argument}: "), text
    assert fragment in text, text
    assert "\n" not in text and len(text) < 400, text
    assert isinstance(exc, ArgumentError) and exc.argument == argument and exc.exit_code == 2


@pytest.mark.parametrize("entry, case", PARAMS, ids=[f"{e}-{case_id(c)}" for e, c in PARAMS])
def test_each_bad_argument_is_named_before_any_work(entry, case, tmp_path):
    argument, value, fragment = case
    (tmp_path / "file.txt").write_text("not a folder")
    with api.Session() as session:
        warm = api._session()  # the process's session, which render and reference use
        before = work_done(session), work_done(warm)
        with pytest.raises(Exception) as caught:
            call(entry, session, argument, placed(value, tmp_path))
        assert_names(caught.value, argument, fragment)
        assert (work_done(session), work_done(warm)) == before
        assert not before[0][0]  # the fresh session never made a context


def test_frame_and_time_together_and_out_of_the_clocks_range():
    with pytest.raises(ArgumentError) as caught:
        api.load(ANIMATED, frame=1, time=1.0)
    assert_names(caught.value, "frame", "give frame= or time=, not both")
    with pytest.raises(ArgumentError) as caught:  # finite, but 24e30 frames: past u_frame's int32
        api.load(ANIMATED, time=1e30)
    assert_names(caught.value, "time", "outside the 32-bit frame numbers")
    assert api.load(ANIMATED, time=-1.5).time == -1.5  # before 0 is allowed, as --time's


def test_a_session_refuses_a_bad_backend_or_folder_when_made(tmp_path):
    for backend, fragment in [("nope", "'nope' is not one of auto, egl, osmesa"), (5, "5 is not one of")]:
        with pytest.raises(ArgumentError) as caught:
            api.Session(backend)
        assert_names(caught.value, "backend", fragment)
    for folders, fragment in [(5, "not int 5"), ([tmp_path / "missing"], "is not an existing folder")]:
        with pytest.raises(ArgumentError) as caught:
            api.Session(allow_read=folders)
        assert_names(caught.value, "allow_read", fragment)
    assert api.Session("EGL")._session.backend == "EGL"  # names are case-blind, as the CLI's


@pytest.fixture(scope="module")
def image():
    with api.Session() as session:
        yield session.render(GOOD)


@pytest.mark.parametrize(
    "kwargs, argument, fragment",
    [
        ({"path": 5}, "path", "a path (a str or a pathlib.Path), not int 5"),
        ({"path": b"a.png"}, "path", "not bytes"),
        ({"path": "a\0.png"}, "path", "must not contain a NUL character"),
        ({"path": "x" * 5000 + ".png"}, "path", "over the limit of 4096"),
        ({"path": "{tmp}"}, "path", "a folder, not a regular file"),
        ({"path": "{tmp}/a.jpg"}, "path", ".jpg is not an output format (png, exr)"),
        ({"path": "{tmp}/a", "format": "jpg"}, "format", "'jpg' is not an output format (png, exr)"),
        ({"path": "{tmp}/a", "format": 5}, "format", "5 is not an output format"),
        ({"path": "{tmp}/a", "format": ""}, "format", "'' is not an output format"),
        ({"path": "{tmp}/a.png", "format": "exr"}, "path", "the suffix .png contradicts --format exr"),
    ],
)
def test_image_save_names_its_bad_argument(image, tmp_path, kwargs, argument, fragment):
    kwargs = {k: placed(v, tmp_path) for k, v in kwargs.items()}
    with pytest.raises(ArgumentError) as caught:
        image.save(**kwargs)
    assert_names(caught.value, argument, fragment)
    assert not list(tmp_path.iterdir())  # nothing written, not even a temporary file


def test_image_save_reports_what_the_system_refuses(image, tmp_path):
    """A name the file system cannot hold (over 255 bytes) is a RenderError naming the file."""
    with pytest.raises(RenderError) as caught:
        image.save(tmp_path / ("x" * 300 + ".png"))
    assert "cannot write the image" in str(caught.value) and "File name too long" in str(caught.value)
    saved = image.save(tmp_path / "upper", format="PNG")  # a format's name is case-blind
    assert saved.name == "upper.png" and saved.read_bytes()[:4] == b"\x89PNG"


@pytest.mark.parametrize(
    "array, settings, argument, fragment",
    [
        ([[1.0]], None, "array", "not list of shape (1, 1)"),
        (np.zeros((4, 4)), None, "array", "not ndarray of shape (4, 4)"),
        (np.zeros((4, 4, 3)), None, "array", "of shape (4, 4, 3)"),
        (np.zeros((0, 4, 4)), None, "array", "of shape (0, 4, 4)"),
        (np.full((2, 2, 4), "a"), None, "array", "an (H, W, 4) array of numbers"),
        ([[[1, 2, 3, 4]], [[1, 2]]], None, "array", "not list of shape None"),
        ("pixels", None, "array", "not str"),
        (np.zeros((2, 2, 4)), 5, "settings", "a mapping (the validated scene's data), not 5"),
    ],
)
def test_an_image_made_by_hand_checks_its_array(array, settings, argument, fragment):
    with pytest.raises(ArgumentError) as caught:
        api.Image(array, settings)
    assert_names(caught.value, argument, fragment)


def test_an_image_made_by_hand_is_float32_and_encodes():
    made = api.Image([[[0.0, 0.5, 1.0, 1.0]] * 3] * 2)
    assert made.array.dtype == np.float32 and made.size == (3, 2)
    assert made.rgba8().shape == (2, 3, 3) and made.rgba8()[0, 0].tolist() == [0, 188, 255]
    with pytest.raises(LighthouseError, match="no scene to save with"):
        made.save("never.png")


@pytest.fixture
def scene_file(tmp_path) -> Path:
    path = tmp_path / "s.yaml"
    path.write_text(GOOD)
    return path


VARY = {"shading.model": ["phong"]}
COMPARES = [
    ({"scene": {"objects": [{"mesh": "sphere"}]}}, "scene", "compare takes a scene file's path"),
    ({"scene": GOOD}, "scene", "compare takes a scene file's path"),
    ({"scene": 42}, "scene", "compare takes a scene file's path"),
    ({"scene": "a\0b.yaml"}, "scene", "must not contain a NUL character"),
    ({"vary": 5}, "vary", "not int 5"),
    ({"vary": "shading.model=phong"}, "vary", "not str"),
    ({"vary": {}}, "vary", "give at least one key to vary"),
    ({"vary": []}, "vary", "give at least one key to vary"),
    ({"vary": [5]}, "vary", 'each item is a "key=v1,v2" string'),
    ({"vary": {5: [1]}}, "vary", "keys are key paths"),
    ({"vary": {"shading.model": "phong"}}, "vary", "shading.model: a list of values, not str 'phong'"),
    ({"vary": {"shading.model": 5}}, "vary", "shading.model: a list of values, not int 5"),
    ({"vary": {"camera.fov": [30, math.nan]}}, "vary", "camera.fov[1]: expected a finite number"),
    ({"vary": {"shading.model": [object()]}}, "vary", "shading.model[0]: object"),
    ({"vary": {"camera.position": [cyclic()]}}, "vary", "holds itself (a cycle)"),
    ({"baseline": 5}, "baseline", 'a (key, value) pair or a "key=value" string, not int 5'),
    ({"baseline": ("shading.model",)}, "baseline", "a (key, value) pair, not 1 items"),
    ({"baseline": ("a", "b", "c")}, "baseline", "not 3 items"),
    ({"baseline": (5, "phong")}, "baseline", "keys are key paths"),
    ({"baseline": ("shading.model", object())}, "baseline", "is not plain data"),
    ({"reference": "no"}, "reference", "True or False, not str 'no'"),
    ({"reference": 1}, "reference", "True or False, not int 1"),
    ({"diff": None}, "diff", "True or False, not NoneType None"),
    ({"keep_floats": "yes"}, "keep_floats", "True or False"),
    ({"raise_errors": 0}, "raise_errors", "True or False"),
    ({"session": 5}, "session", "a lighthouse.Session, not 5"),
    ({"jobs": 0}, "jobs", "0 is below 1"),
    ({"jobs": 257}, "jobs", "257 is above 256"),
    ({"jobs": 10**9}, "jobs", "is above 256"),
    ({"jobs": 1.5}, "jobs", "not float 1.5"),
    ({"jobs": math.nan}, "jobs", "not float nan"),
    ({"jobs": "2"}, "jobs", "not str '2'"),
    ({"jobs": True}, "jobs", "not bool True"),
    ({"progress": 5}, "progress", "a callable wrapping an iterable"),
    ({"set": {"camera.fov": math.nan}}, "set", "camera.fov: expected a finite number"),
    ({"set": "a=b"}, "set", "not str"),
    ({"size": "big"}, "size", "not str 'big'"),
    ({"size": (8, -8)}, "size", "-8 is below 1"),
]


@pytest.mark.parametrize("kwargs, argument, fragment", COMPARES, ids=[c[1] for c in COMPARES])
def test_compare_names_its_bad_argument_before_any_cell(scene_file, kwargs, argument, fragment):
    with api.Session() as session:
        given = {"scene": scene_file, "vary": VARY, "session": session, **kwargs}
        scene, vary = given.pop("scene"), given.pop("vary")
        before = work_done(session)
        with pytest.raises(ArgumentError) as caught:
            api.compare(scene, vary, **given)
        assert_names(caught.value, argument, fragment)
        assert work_done(session) == before and not before[0]


def test_a_sheet_saves_as_png_or_exr_and_names_a_bad_path(tmp_path, scene_file):
    with api.Session() as session:
        png_only = api.compare(scene_file, VARY, session=session, keep_floats=False)
    for path, fragment in [
        (5, "not int 5"),
        (tmp_path / "sheet.jpg", "a sheet is a .png or .exr file, not '.jpg'"),
        (tmp_path / "sheet.exr", "a sheet in EXR needs the cells' float images: compare(keep_floats=True)"),
        (str(tmp_path / "sheet\0.png"), "must not contain a NUL character"),
    ]:
        with pytest.raises(ArgumentError) as caught:
            png_only.save(path)
        assert_names(caught.value, "path", fragment)
    assert not list(tmp_path.glob("sheet*"))
    assert png_only.save(tmp_path / "sheet.png").read_bytes()[:4] == b"\x89PNG"


def test_a_baseline_pair_names_its_cell_as_the_string_does(scene_file):
    """(key, value) with a string value was serialised as JSON ('"phong"') and matched no cell."""
    with api.Session() as session:
        pair = api.compare(
            scene_file, {"shading.model": ["phong", "lambert"]}, diff=True, baseline=("shading.model", "phong"),
            session=session,
        )  # fmt: skip
        text = api.compare(
            scene_file, ["shading.model=phong,lambert"], diff=True, baseline="shading.model=phong",
            session=session,
        )  # fmt: skip
    strip = [{k: v for k, v in c.items() if k != "render_s"} for c in pair.table["cells"]]
    assert strip == [{k: v for k, v in c.items() if k != "render_s"} for c in text.table["cells"]]
    assert len(strip) == 2


def leaves(levels: int) -> dict:
    """A scene whose deepest value is at ``levels`` (the root mapping is level 1): lists inside x."""
    node: list = []
    for _ in range(levels - 2):
        node = [node]
    return {"x": node}


@pytest.mark.parametrize("levels", [MAX_YAML_DEPTH, MAX_YAML_DEPTH + 1])
def test_a_dict_meets_the_yaml_files_depth_limit_at_the_same_level(levels):
    """At the limit both are read (and both refused for the unknown key x); one past it, both are
    refused for their depth."""
    data = leaves(levels)
    with pytest.raises(SceneError) as from_yaml:
        api.load(json.dumps(data))  # JSON is YAML: the same document as text
    with pytest.raises(SceneError) as from_dict:
        api.load(data)
    too_deep = levels > MAX_YAML_DEPTH
    assert (f"nested deeper than {MAX_YAML_DEPTH}" in str(from_yaml.value)) is too_deep
    assert (f"nested deeper than {MAX_YAML_DEPTH}" in str(from_dict.value)) is too_deep
    assert isinstance(from_dict.value, ArgumentError) is too_deep


@pytest.mark.parametrize("values", [MAX_YAML_NODES, MAX_YAML_NODES + 1])
def test_a_dict_meets_the_yaml_files_value_limit_at_the_same_count(values):
    """The root, the key x and its list are 3 values (keys count, as YAML's composer counts them)."""
    data = {"x": [0] * (values - 3)}
    with pytest.raises(SceneError) as from_yaml:
        api.load(json.dumps(data))
    with pytest.raises(SceneError) as from_dict:
        api.load(data)
    over = values > MAX_YAML_NODES
    assert (f"more than {MAX_YAML_NODES} values" in str(from_yaml.value)) is over
    assert (f"more than {MAX_YAML_NODES} values" in str(from_dict.value)) is over


def test_shared_values_are_not_a_cycle_and_plain_forms_are_taken():
    """A value used twice (a YAML alias's shape) is copied twice; tuples, NumPy numbers and arrays,
    whole floats and Fractions are the plain data they stand for."""
    material = {"color": (0.2, np.float32(0.5), 1.0), "ks": np.float64(0.25)}
    scene = {
        "objects": [
            {"name": "a", "mesh": "sphere", "material": material, "translate": np.array([-1, 0, 0])},
            {"name": "b", "mesh": "sphere", "material": material, "translate": (1, 0, 0)},
        ],
        "render": {"size": [np.int64(16), 12]},
    }
    file = api.load(
        scene, set={"camera.fov": np.float32(30), "name": "sphères 😀"}, size=(np.int64(20), 10.0)
    )
    a, b = file.scene.objects
    assert a.material == b.material and tuple(a.material.color) == (0.2, 0.5, 1.0) and a.material.ks == 0.25
    assert tuple(a.translate) == (-1, 0, 0) and tuple(b.translate) == (1, 0, 0)
    assert file.scene.camera.fov == 30 and file.scene.name == "sphères 😀"
    assert list(file.scene.render.size) == [20, 10]
    assert material == {"color": (0.2, np.float32(0.5), 1.0), "ks": np.float64(0.25)}  # not edited
    animated = api.load(ANIMATED, frame=np.int64(12))
    assert animated.frame == 12 and animated.time == 0.5
    assert api.load(ANIMATED, frame=12.0).frame == 12 and api.load(ANIMATED, time=Fraction(1, 2)).frame == 12


def test_the_argument_error_is_a_scene_error_a_type_error_and_a_value_error():
    """Code written against the first API (``except TypeError``) still catches it, a worker's
    pickles whole, and the CLI maps it to exit 2 as every bad input."""
    with pytest.raises(ArgumentError) as caught:
        api.load({"objects": [{"mesh": "sphere", "scale": math.nan}]})
    exc = caught.value
    assert isinstance(exc, (SceneError, TypeError, ValueError)) and exc.exit_code == 2
    assert exc.key == "objects[0].scale" and exc.argument == "scene"
    again = pickle.loads(pickle.dumps(exc))
    assert (type(again), str(again), again.key, again.argument) == (ArgumentError, str(exc), exc.key, "scene")
    with pytest.raises(TypeError):
        api.render(42)  # as tests/test_api.py asks of the first API


CUSTOM_TWO = """
objects:
  - {name: plain, mesh: sphere, translate: [-1, 0, 0]}
  - {name: mine, mesh: sphere, translate: [1, 0, 0], shading: {model: custom, glsl: custom_wrap.glsl}}
uniforms: {u_wrap: 0.6}
render: {size: [8, 8]}
"""


def test_the_reference_of_a_custom_model_says_it_has_no_formula_for_it():
    """The scene's model or one object's: the object is named, and so is its GLSL file."""
    with api.Session() as session:
        for scene, base, name in [
            (ROOT / "scenes" / "custom_wrap.yaml", None, "sphere"),
            (CUSTOM_TWO, ROOT / "scenes", "mine"),
        ]:
            with pytest.raises(SceneError) as caught:
                session.reference(scene, size=(8, 8), base_dir=base)
            text = str(caught.value)
            assert text.startswith(f"{name}: no exact reference for shading.model custom (custom_wrap.glsl)")
            assert "your own GLSL" in text and "the built-in models alone (lambert," in text
        # the same objects with a built-in model have one: only the custom model is refused
        built_in = CUSTOM_TWO.replace("{model: custom, glsl: custom_wrap.glsl}", "{model: lambert}")
        plain = session.reference(built_in.replace("uniforms: {u_wrap: 0.6}\n", ""), base_dir=ROOT / "scenes")
        assert plain.size == (8, 8) and plain.coverage.sum() > 0


# render_files (lighthouse/batches.py): each bad argument named before any scene is read or written.
BATCH_CASES = [
    ({"scenes": 5}, "scenes", "a list of scene files' paths"),
    ({"scenes": "a.yaml"}, "scenes", "a list of scene files' paths"),  # was iterated by character
    ({"scenes": [5]}, "scenes", "scene files' paths"),
    ({"output": 5}, "output", "a path"),  # wrote 5.png in the working directory
    ({"format": "jpg"}, "format", "is not one of png, exr"),  # was a KeyError
    ({"jobs": 0}, "jobs", "is below 1"),
    ({"jobs": math.nan}, "jobs", "a whole number of worker processes"),
    ({"jobs": 10**6}, "jobs", "is above 256"),
    ({"backend": 5}, "backend", "is not one of"),
    ({"dask": 5}, "dask", "a scheduler's address"),
    ({"glsl": "/no/such/folder"}, "glsl", "is not an existing folder"),
    ({"strict": "yes"}, "strict", "True or False"),
    ({"on_result": 5}, "on_result", "a function of one Outcome"),
    ({"allow_read": ["/no/such/folder"]}, "allow_read", "is not an existing folder"),
]


@pytest.mark.parametrize(("kwargs", "argument", "fragment"), BATCH_CASES, ids=[c[1] for c in BATCH_CASES])
def test_render_files_names_its_bad_argument_before_any_work(
    tmp_path, monkeypatch, kwargs, argument, fragment
):
    import lighthouse

    monkeypatch.chdir(tmp_path)
    (tmp_path / "s.yaml").write_text("render: {size: [8, 8]}\nobjects: [{mesh: sphere}]\n")
    given = {"scenes": ["s.yaml"], "output": "out/", **kwargs}
    with pytest.raises(ArgumentError) as err:
        lighthouse.render_files(given.pop("scenes"), given.pop("output"), **given)
    assert str(err.value).startswith(f"{argument}: ") and fragment in str(err.value), str(err.value)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["s.yaml"]  # nothing written


def test_render_files_allow_read_reaches_every_way_of_running(tmp_path, monkeypatch):
    """allow_read= in this process and in worker processes alike (the Dask path: test_render_dask)."""
    import lighthouse

    secret = tmp_path / "secret"
    secret.mkdir()
    (secret / "t.obj").write_text("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n")
    work = tmp_path / "work"
    work.mkdir()
    (work / "s.yaml").write_text("render: {size: [8, 8]}\nobjects: [{mesh: ../secret/t.obj}]\n")
    monkeypatch.chdir(work)
    for jobs in (1, 2):
        refused = lighthouse.render_files(["s.yaml"], f"out{jobs}/", jobs=jobs)
        assert refused.exit_code == 2 and "is outside the folders" in refused.failed[0].error
        allowed = lighthouse.render_files(["s.yaml"], f"out{jobs}/", jobs=jobs, allow_read=[secret])
        assert allowed.exit_code == 0 and (work / f"out{jobs}" / "s.png").is_file()


def test_the_reference_is_refused_past_its_memory_budget_before_a_ray_is_cast():
    """Measured at 320-363 bytes a pixel (lighthouse/limits.py); 4096 square would take about 6.2 GiB."""
    import time

    from lighthouse.limits import EXACT_REFERENCE_BYTES_PER_PIXEL, MAX_REFERENCE_BYTES, reference_problem

    side = int((MAX_REFERENCE_BYTES / EXACT_REFERENCE_BYTES_PER_PIXEL) ** 0.5)
    assert reference_problem(side, side) is None and reference_problem(side + 1, side + 1) is not None
    start = time.perf_counter()
    with pytest.raises(
        SceneError, match=r"render\.size: the exact reference of 4096x4096 needs about 6\.2 GiB"
    ):
        api.reference("objects: [{mesh: sphere}]", size=(4096, 4096))
    small = time.perf_counter()
    api.reference("objects: [{mesh: sphere}]", size=(64, 64))
    assert small - start < 2 * (time.perf_counter() - small) + 0.5  # refused without the work
