"""The file-access policy (lighthouse/scene/access.py): every kind of path a scene can name, and
every file a mesh file names, pointed at a secret outside the folders the scene may read, by an
absolute path, by ``../`` and through a symlink inside the scene's folder. Each is one located
error that names the path as written and the option that would allow it; no output stream holds
the secret's token or its size, and nothing tells whether it exists. With ``--allow-read`` (or the
API's ``allow_read=``, or LIGHTHOUSE_ALLOW_READ) the same scene reads it.

The layout: the secrets in ``tmp/secret/``; the working directory ``tmp/work/`` (the good scenes
of the batch); the hostile scene in ``tmp/work/hostile/``. Neither root holds a secret.
"""

from __future__ import annotations

import os
import secrets
from pathlib import Path

import numpy as np
import pytest
from PIL import Image, PngImagePlugin

from lighthouse.errors import SceneError
from tests.hostile.harness import assert_one_located_error, batch, lighthouse

TOKEN = "TOKEN" + secrets.token_hex(8)
OUTSIDE = "is outside the folders this scene may read"
TRIANGLE_OBJ = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"
# Every secret is padded to a size no message could hold by chance.
SIZE = 7919


def _pad(data: bytes, comment: bytes) -> bytes:
    """``data`` and a last line ``comment`` padded with spaces to SIZE bytes."""
    return data + b"\n" + comment + b" " * (SIZE - len(data) - len(comment) - 2) + b"\n"


def _png() -> bytes:
    import io

    info = PngImagePlugin.PngInfo()
    info.add_text("secret", TOKEN)
    buffer = io.BytesIO()
    Image.fromarray(np.full((4, 4, 3), 200, np.uint8)).save(buffer, format="PNG", pnginfo=info)
    data = buffer.getvalue()
    return data + b"\0" * (SIZE - len(data))  # bytes after IEND: still a readable PNG


def _secrets(root: Path) -> Path:
    folder = root / "secret"
    folder.mkdir()
    (folder / "secret.obj").write_bytes(_pad(TRIANGLE_OBJ.encode(), f"# {TOKEN}".encode()))
    (folder / "secret.glsl").write_bytes(_pad(b"", f"{TOKEN} this is not GLSL".encode()))
    (folder / "secret.png").write_bytes(_png())
    (folder / "secret.bin").write_bytes(TOKEN.encode() + b"\0" * (SIZE - len(TOKEN)))
    (folder / "secret.mtl").write_bytes(_pad(b"newmtl m\nKd 1 0 0\n", f"# {TOKEN}".encode()))
    (folder / "glsl").mkdir()
    return folder


@pytest.fixture
def layout(tmp_path):
    secret = _secrets(tmp_path)
    work = tmp_path / "work"
    (work / "hostile").mkdir(parents=True)
    return secret, work, work / "hostile"


def _ref(way: str, secret: Path, scene_dir: Path, name: str) -> str:
    """How the scene names ``secret/name``: absolutely, by ``../``, or by a symlink beside it."""
    target = secret / name
    if way == "absolute":
        return str(target)
    if way == "dotdot":
        return f"../../secret/{name}"
    link = scene_dir / f"link_{name}"
    link.symlink_to(target, target_is_directory=target.is_dir())
    return link.name


# Each kind of path a scene names: (the scene, given the name of the secret file; the file; the key).
SCENE_PATHS = {
    "mesh": (lambda r: f"objects: [{{mesh: '{r}'}}]", "secret.obj", "objects[0].mesh"),
    "albedo_map": (
        lambda r: f"objects: [{{mesh: plane, material: {{albedo_map: '{r}'}}}}]",
        "secret.png",
        "objects[0].material.albedo_map",
    ),
    "ramp": (
        lambda r: f"shading: {{model: cel, ramp: {{image: '{r}'}}}}\nobjects: [{{mesh: sphere}}]",
        "secret.png",
        "shading.ramp.image",
    ),
    "custom_glsl": (
        lambda r: f"shading: {{model: custom, glsl: '{r}'}}\nobjects: [{{mesh: sphere}}]",
        "secret.glsl",
        "shading.glsl",
    ),
    "sampler_uniform": (
        lambda r: (
            "shading: {model: custom, glsl: ok.glsl}\n"
            f"uniforms: {{u_tex: '{r}'}}\nobjects: [{{mesh: sphere}}]"
        ),
        "secret.png",
        "uniforms.u_tex",
    ),
    "shaders_folder": (lambda r: f"shaders: '{r}'\nobjects: [{{mesh: sphere}}]", "glsl", "shaders"),
}
WAYS = ("absolute", "dotdot", "symlink")
OK_GLSL = """uniform sampler2D u_tex;
vec3 custom_direct(vec3 N, vec3 L, vec3 V, vec3 radiance, vec3 albedo) { return vec3(0.0); }
vec3 custom_ambient(vec3 N, vec3 V, vec3 albedo) { return texture(u_tex, vec2(0.5)).rgb; }
"""


def _clean(text: str) -> None:
    assert TOKEN not in text, text
    assert str(SIZE) not in text, text


def _write_scene(scene_dir: Path, body: str) -> Path:
    (scene_dir / "ok.glsl").write_text(OK_GLSL)
    path = scene_dir / "scene.yaml"
    path.write_text("render: {size: [16, 16]}\n" + body + "\n")
    return path


@pytest.fixture(scope="module")
def session():
    from lighthouse.frame import Renderer

    with Renderer() as s:
        yield s


@pytest.mark.parametrize("way", WAYS)
@pytest.mark.parametrize("kind", sorted(SCENE_PATHS))
def test_every_path_a_scene_names_is_held_to_the_roots(layout, session, monkeypatch, capfd, kind, way):
    secret, work, scene_dir = layout
    monkeypatch.chdir(work)
    scene_of, name, key = SCENE_PATHS[kind]
    ref = _ref(way, secret, scene_dir, name)
    path = _write_scene(scene_dir, scene_of(ref))
    with pytest.raises(SceneError) as err:
        session.render(session.load(path))
    message = str(err.value)
    # The path as written (quoted whole up to 240 characters: these are under 200).
    assert OUTSIDE in message and f"'{ref}'" in message and "--allow-read DIR" in message, message
    assert f": {key}: " in message, message  # located at the key that names it
    _clean(message)
    out, errors = capfd.readouterr()
    _clean(out + errors)


def _gltf(buffer_uri: str, image_uri: str | None) -> str:
    """A one-triangle glTF whose buffer (and, where given, base colour texture) are files."""
    import json

    doc = {
        "asset": {"version": "2.0"},
        "scene": 0,
        "scenes": [{"nodes": [0]}],
        "nodes": [{"mesh": 0}],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1}]}],
        "buffers": [{"uri": buffer_uri, "byteLength": 42}],
        "bufferViews": [
            {"buffer": 0, "byteOffset": 0, "byteLength": 36},
            {"buffer": 0, "byteOffset": 36, "byteLength": 6},
        ],
        "accessors": [
            {"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3",
             "min": [0, 0, 0], "max": [1, 1, 0]},
            {"bufferView": 1, "componentType": 5123, "count": 3, "type": "SCALAR"},
        ],
    }  # fmt: skip
    if image_uri is not None:
        doc["images"] = [{"uri": image_uri}]
        doc["textures"] = [{"source": 0}]
        doc["materials"] = [{"pbrMetallicRoughness": {"baseColorTexture": {"index": 0}}}]
        doc["meshes"][0]["primitives"][0]["material"] = 0
    return json.dumps(doc)


def _triangle_bin() -> bytes:
    positions = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0]], np.float32)
    return positions.tobytes() + np.array([0, 1, 2], np.uint16).tobytes()


# Each kind of file a mesh file names: (the files beside the scene, given the secret's name; the
# secret; what the error says names it).
MESH_PATHS = {
    "gltf buffer": (lambda r: {"m.gltf": _gltf(r, None)}, "secret.bin", "its buffer"),
    "gltf image": (
        lambda r: {"m.gltf": _gltf("m.bin", r), "m.bin": _triangle_bin()},
        "secret.png",
        "its texture",
    ),
    "obj mtllib": (
        lambda r: {"m.obj": f"mtllib {r}\nusemtl m\n" + TRIANGLE_OBJ},
        "secret.mtl",
        "material library",
    ),
    "mtl map_Kd": (
        lambda r: {"m.obj": "mtllib m.mtl\nusemtl m\n" + TRIANGLE_OBJ, "m.mtl": f"newmtl m\nmap_Kd {r}\n"},
        "secret.png",
        "its texture",
    ),
}


@pytest.mark.parametrize("way", WAYS)
@pytest.mark.parametrize("kind", sorted(MESH_PATHS))
def test_every_file_a_mesh_file_names_is_held_to_the_roots(layout, session, monkeypatch, capfd, kind, way):
    secret, work, scene_dir = layout
    monkeypatch.chdir(work)
    files_of, name, what = MESH_PATHS[kind]
    path = _write_scene(scene_dir, _mesh_scene(scene_dir, files_of(_ref(way, secret, scene_dir, name))))
    with pytest.raises(SceneError) as err:
        session.render(session.load(path))
    message = str(err.value)
    assert OUTSIDE in message and what in message and ": objects[0].mesh: " in message, message
    _clean(message)
    out, errors = capfd.readouterr()
    _clean(out + errors)


def _mesh_scene(scene_dir: Path, files: dict) -> str:
    for file, text in files.items():
        (scene_dir / file).write_bytes(text if isinstance(text, bytes) else text.encode())
    mesh = next(f for f in files if f.startswith("m.") and f.endswith(("gltf", "obj")))
    return f"objects: [{{mesh: {mesh}}}]"


CLI_CASES = {**{k: ("scene", k) for k in SCENE_PATHS}, **{k: ("mesh", k) for k in MESH_PATHS}}


@pytest.mark.parametrize("case", sorted(CLI_CASES))
def test_the_cli_refuses_in_one_line_and_the_batch_goes_on(layout, case):
    """Through the CLI, between two good scenes of one batch: exit 2, one located line, both good
    images written, within the time and memory bounds, and no output stream holds the secret."""
    secret, work, scene_dir = layout
    table, kind = CLI_CASES[case]
    if table == "scene":
        scene_of, name, key = SCENE_PATHS[kind]
        body = scene_of(_ref("dotdot", secret, scene_dir, name))
    else:
        files_of, name, _ = MESH_PATHS[kind]
        body, key = (
            _mesh_scene(scene_dir, files_of(_ref("dotdot", secret, scene_dir, name))),
            "objects[0].mesh",
        )
    path = _write_scene(scene_dir, body)
    run = batch(work, path.relative_to(work))
    line = assert_one_located_error(run, work, 2, OUTSIDE, "hostile/scene.yaml:")
    assert f" {key}: " in line and "--allow-read DIR" in line, line
    _clean("\n".join(run.out + run.err))


def test_lighthouse_shaders_prints_no_file_outside(layout):
    """``lighthouse shaders`` prints every source it assembles: never a file outside the roots."""
    secret, work, scene_dir = layout
    path = _write_scene(scene_dir, f"shading: {{model: custom, glsl: '{secret / 'secret.glsl'}'}}\n"
                        "objects: [{mesh: sphere}]")  # fmt: skip
    shaders = lighthouse("shaders", str(path.relative_to(work)), cwd=work)
    assert shaders.code == 2 and OUTSIDE in "\n".join(shaders.err)
    _clean("\n".join(shaders.out + shaders.err))


def test_allow_read_lets_the_same_scene_read_it(layout):
    secret, work, scene_dir = layout
    path = _write_scene(scene_dir, "objects: [{mesh: '../../secret/secret.obj'}]")
    refused = lighthouse("render", str(path), "-o", "out/a.png", cwd=work)
    assert refused.code == 2 and OUTSIDE in refused.err[0]
    allowed = lighthouse("render", str(path), "-o", "out/b.png", "--allow-read", str(secret), cwd=work)
    assert allowed.code == 0, allowed.err
    assert (work / "out/b.png").is_file() and not (work / "out/a.png").exists()


def test_the_api_and_the_environment_hold_the_same_policy(layout, monkeypatch):
    import lighthouse as lh

    secret, work, scene_dir = layout
    monkeypatch.chdir(work)
    scene = {"render": {"size": [16, 16]}, "objects": [{"mesh": "../../secret/secret.obj"}]}
    with lh.Session() as s:
        with pytest.raises(SceneError, match=OUTSIDE) as err:
            s.render(scene, base_dir=scene_dir)
        _clean(str(err.value))
        image = s.render(scene, base_dir=scene_dir, allow_read=[secret])
        assert image.coverage.sum() > 0  # the secret mesh drawn: the folder was allowed
        with pytest.raises(SceneError, match=OUTSIDE):
            s.render(scene, base_dir=scene_dir)  # one call's folder is that call's alone
        monkeypatch.setenv("LIGHTHOUSE_ALLOW_READ", str(secret))
        assert s.render(scene, base_dir=scene_dir).coverage.sum() > 0
    with pytest.raises(SceneError, match=r"allow_read: .* is not an existing folder"):
        lh.Session(allow_read=[secret / "secret.obj"])


def test_a_missing_file_outside_is_told_as_an_existing_one(layout, session, monkeypatch):
    """Nothing tells whether a path outside the roots exists: the same words either way."""
    _, work, scene_dir = layout
    monkeypatch.chdir(work)
    messages = []
    for name in ("secret.obj", "absent.obj"):
        path = _write_scene(scene_dir, f"objects: [{{mesh: '../../secret/{name}'}}]")
        with pytest.raises(SceneError) as err:
            session.load(path)
        messages.append(str(err.value).replace(name, "NAME"))
    assert messages[0] == messages[1]


@pytest.mark.parametrize("option", ["--glsl", "--allow-read"])
def test_a_folder_option_refuses_a_device(tmp_path, option):
    """click's file_okay=False let /dev/null through as --glsl: a render went on without it."""
    (tmp_path / "s.yaml").write_text("render: {size: [16, 16]}\nobjects: [{mesh: sphere}]\n")
    run = lighthouse("render", "s.yaml", option, "/dev/null", "-o", "out.png", cwd=tmp_path)
    assert run.code == 2 and f"Invalid value for '{option}': '/dev/null' is not a folder" in run.err[-1]
    assert not (tmp_path / "out.png").exists()


def test_trimeshs_resolver_is_held_to_the_same_roots(layout, monkeypatch):
    """What mesh_checks does not foresee trimesh still reads through PolicyResolver: a name outside
    the roots is not found (trimesh's own resolver tries the bare name in the mesh's folder too), a
    FIFO and a folder are not opened, and nothing is ever written beside the mesh file."""
    from lighthouse.scene.access import ReadAccess
    from lighthouse.scene.mesh_resolver import PolicyResolver

    secret, work, scene_dir = layout
    monkeypatch.chdir(work)
    (scene_dir / "m.bin").write_bytes(b"inside")
    os.mkfifo(scene_dir / "pipe.bin")
    (scene_dir / "sub").mkdir()
    resolver = PolicyResolver(scene_dir / "m.gltf", ReadAccess.for_scene(scene_dir / "scene.yaml"))
    assert resolver.get("m.bin") == b"inside" and resolver.get("/m.bin") == b"inside"
    assert resolver.get("sub/../m.bin") == b"inside"
    for name in ("../../secret/secret.bin", str(secret / "secret.bin"), "pipe.bin", ".", "absent.bin"):
        with pytest.raises(FileNotFoundError):
            resolver.get(name)
    (scene_dir / "secret.bin").symlink_to(secret / "secret.bin")  # the bare name: a link out
    with pytest.raises(FileNotFoundError):
        resolver.get("../../secret/secret.bin")
    with pytest.raises(ValueError, match="outside the folders"):
        resolver.absolute("../../secret/secret.bin")
    assert resolver.get("elsewhere/m.bin") == b"inside"  # trimesh's fallback: the bare name, beside
    sub = resolver.namespaced("sub")
    assert sub.access is resolver.access and Path(sub.parent) == scene_dir / "sub"
    with pytest.raises(PermissionError):
        resolver.write("m.bin", b"x")
    assert (scene_dir / "m.bin").read_bytes() == b"inside"


def test_the_roots_are_the_scenes_folder_the_working_directory_and_the_allowed(tmp_path, monkeypatch):
    """ReadAccess.for_scene by hand: each root resolved (symlinks followed), none twice, the GLSL
    roots apart; a path equal to a root or below one is inside, a sibling with a root's name as its
    prefix is not."""
    from lighthouse.scene.access import ReadAccess, inside

    for d in ("scene", "cwd", "more", "glsl", "scene-sibling"):
        (tmp_path / d).mkdir()
    (tmp_path / "link").symlink_to(tmp_path / "more")
    monkeypatch.chdir(tmp_path / "cwd")
    monkeypatch.setenv("LIGHTHOUSE_ALLOW_READ", os.pathsep.join([str(tmp_path / "more"), ""]))
    access = ReadAccess.for_scene(tmp_path / "scene" / "s.yaml", [tmp_path / "link"], [tmp_path / "glsl"])
    assert access.base == tmp_path / "scene"
    assert access.roots == (tmp_path / "scene", tmp_path / "cwd", tmp_path / "more")
    assert access.glsl_roots == (tmp_path / "glsl",)
    assert inside(tmp_path / "scene", access.roots) and inside(tmp_path / "scene" / "a" / "b", access.roots)
    assert not inside(tmp_path / "scene-sibling" / "x", access.roots) and not inside(tmp_path, access.roots)
    assert access.path("x.png", "image") == tmp_path / "scene" / "x.png"
    assert access.path("../more/x.png", "image") == tmp_path / "more" / "x.png"
    assert access.path("../glsl/m.glsl", "GLSL file", glsl=True) == tmp_path / "glsl" / "m.glsl"
    with pytest.raises(SceneError, match=r"^image '\.\./glsl/x\.png' is outside"):
        access.path("../glsl/x.png", "image")  # the GLSL roots are for GLSL alone
    with pytest.raises(SceneError, match=r"^image 'a\\x00b' is outside|^image 'a.b' is outside"):
        access.path("a\0b", "image")  # a NUL: no such file anywhere
    moved = access.at(tmp_path / "more")
    assert moved.roots == access.roots and moved.path("y.bin", "buffer") == tmp_path / "more" / "y.bin"
