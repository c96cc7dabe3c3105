"""The GLSL roots are a sandbox: an include that leaves them (absolute, a '..' climbing out, a
symlink pointing out) is a located error naming the include, decided before the target is read,
so its text never reaches a message; includes inside the roots work as before. A scene's
``shaders:`` must be an existing folder (a located error at the key), and watching it never
recurses into its tree."""

from __future__ import annotations

import os
import re
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from lighthouse.errors import SceneError, ShaderError
from lighthouse.shaders import assemble, builtin_glsl_dir, search_path


@pytest.fixture(autouse=True)
def _from_the_roots_folder(tmp_path, monkeypatch):
    """Run from the folder holding the tests' GLSL roots: a file of yours is named from the working
    folder (shaders/assemble.py display_path), so these read as the roots' names, u/..., glsl/..."""
    monkeypatch.chdir(tmp_path)


SECRET = "s3cret-do-not-show"
SCENE = (Path(__file__).parents[2] / "scenes" / "reference_sphere.yaml").read_text()
SCENE = SCENE.replace("size: [512, 512]", "size: [32, 32]")


@pytest.fixture
def roots(tmp_path):
    """A user folder ``u`` beside a secret outside it (an absolute path and a '..' away)."""
    (tmp_path / "secret.txt").write_text(f"{SECRET}\n{SECRET} line 2\n")
    (tmp_path / "u" / "lib").mkdir(parents=True)
    return tmp_path


@pytest.fixture
def reads(monkeypatch):
    """Every file the assembler opens."""
    opened: list[Path] = []
    real = Path.read_text

    def read_text(self, *args, **kwargs):
        opened.append(self.resolve())
        return real(self, *args, **kwargs)

    monkeypatch.setattr(Path, "read_text", read_text)
    return opened


def escapes(tmp: Path) -> dict[str, str]:
    """Each way out, as written in an include of u/lib/chunk.glsl (the symlink made here)."""
    (tmp / "u" / "lib" / "link.glsl").symlink_to(tmp / "secret.txt")
    (tmp / "u" / "outdir").symlink_to(tmp, target_is_directory=True)
    return {
        "absolute": str(tmp / "secret.txt"),
        "dotdot": "../../secret.txt",
        "dotdot-deep": "../lib/../../secret.txt",
        "symlink": "link.glsl",
        "symlinked-folder": "../outdir/secret.txt",
    }


@pytest.mark.parametrize("way", ["absolute", "dotdot", "dotdot-deep", "symlink", "symlinked-folder"])
def test_an_include_leaving_the_roots_is_a_located_error_that_never_reads_it(roots, reads, way):
    include = escapes(roots)[way]
    u = roots / "u"
    (u / "main.frag").write_text('#include "lib/chunk.glsl"\nvoid main() {}\n')
    (u / "lib" / "chunk.glsl").write_text(f'float a;\n#include "{include}"\n')
    with pytest.raises(ShaderError) as err:
        assemble("main.frag", {}, search_path(u))
    message = str(err.value)
    assert re.match(
        rf'^u/lib/chunk\.glsl:2: #include "{re.escape(include)}" is outside the GLSL folders ', message
    )
    assert "(u/, glsl/)" in message
    assert SECRET not in message
    assert (roots / "secret.txt").resolve() not in reads  # decided on the path, never opened


@pytest.mark.parametrize(
    ("name", "expected"),
    [
        ("a\0b.glsl", r'#include "a\\x00b\.glsl" not found'),
        ("loop/x.glsl", r'#include "loop/x\.glsl" is outside the GLSL folders \(u/, glsl/\): a symlink loop'),
        ("x" * 5000, r'#include "x{79}… \(5000 characters\)" not found'),
    ],
)
def test_odd_include_names_are_located_errors(roots, name, expected):
    u = roots / "u"
    (u / "loop").symlink_to(u / "loop2")
    (u / "loop2").symlink_to(u / "loop")
    (u / "main.frag").write_text(f'float a;\n#include "{name}"\n')
    with pytest.raises(ShaderError, match=rf"^u/main\.frag:2: {expected}$"):
        assemble("main.frag", {}, search_path(u))


def test_includes_inside_the_roots_still_resolve(roots):
    u = roots / "u"
    (u / "lib" / "sub").mkdir()
    (u / "main.frag").write_text('#include "lib/a.glsl"\nvoid main() {}\n')
    (u / "lib" / "a.glsl").write_text(
        '#include "../common.glsl"\n#include "sub/b.glsl"\n#include "alias.glsl"\n'
    )
    (u / "lib" / "sub" / "b.glsl").write_text('#include "../../common.glsl"\nfloat b;\n')
    (u / "common.glsl").write_text("float common_value;\n")
    (u / "lib" / "alias.glsl").symlink_to(u / "lib" / "sub" / "c.glsl")  # a symlink within the roots
    (u / "lib" / "sub" / "c.glsl").write_text("float c;\n")
    src = assemble("main.frag", {}, search_path(u))
    assert [p.relative_to(u).as_posix() for p in src.files] == [
        "main.frag",
        "lib/a.glsl",
        "common.glsl",
        "lib/sub/b.glsl",
        "lib/sub/c.glsl",
    ]
    assert src.source.count("float common_value;") == 1


def test_a_missing_include_under_a_subfolder_is_still_not_found_rather_than_an_escape(roots):
    u = roots / "u"
    (u / "main.frag").write_text('#include "lib/a.glsl"\n')
    (u / "lib" / "a.glsl").write_text('#include "../missing.glsl"\n')
    with pytest.raises(ShaderError, match=r'^u/lib/a\.glsl:1: #include "\.\./missing\.glsl" not found$'):
        assemble("main.frag", {}, search_path(u))


def test_the_built_in_shaders_assemble_inside_their_own_folder():
    src = assemble("forward.frag", {}, search_path())
    builtin = builtin_glsl_dir().resolve()
    assert all(builtin in f.parents for f in src.files)


def scene_with(tmp: Path, shaders: str) -> Path:
    path = tmp / "s.yaml"
    path.write_text(SCENE + f"shaders: {shaders}\n")
    return path


def test_a_scene_include_escaping_through_its_shaders_folder_fails_and_shows_no_secret(roots, session):
    """The whole path: the scene's shaders: folder overrides a built-in chunk, which climbs out."""
    chunk = (builtin_glsl_dir() / "lib" / "blinn_phong.glsl").read_text()
    (roots / "u" / "lib" / "blinn_phong.glsl").write_text('#include "../../secret.txt"\n' + chunk)
    scene = session.load(scene_with(roots, "u"))
    with pytest.raises(ShaderError) as err:
        session.frame.prepare(scene)
    assert str(err.value).startswith('u/lib/blinn_phong.glsl:1: #include "../../secret.txt" is outside')
    assert SECRET not in str(err.value)


@pytest.mark.parametrize(
    ("shaders", "expected"),
    [
        ("nope", r"'nope' does not exist"),
        ("s.yaml", r"'s.yaml' is not a folder"),
        ("/", r"the shaders: folder '/' is outside the folders this scene may read"),
    ],
)
def test_the_shaders_folder_must_exist_and_be_a_folder(tmp_path, session, shaders, expected):
    line = SCENE.count("\n") + 1
    with pytest.raises(SceneError, match=rf"(^|/)s\.yaml:{line}:10: shaders: {expected}"):
        session.load(scene_with(tmp_path, shaders))  # resolving the scene finds it, before any render


def test_the_shaders_folder_may_be_the_root_only_where_allowed_and_is_refused_then(tmp_path):
    from lighthouse.frame import Renderer

    with (
        Renderer(allow_read=(Path("/"),)) as allowed,
        pytest.raises(SceneError, match=r"shaders: '/' is the file system's root"),
    ):
        allowed.load(scene_with(tmp_path, "/"))


def test_a_shaders_symlink_loop_is_a_located_error(tmp_path, session):
    (tmp_path / "loop").symlink_to(tmp_path / "loop2")
    (tmp_path / "loop2").symlink_to(tmp_path / "loop")
    with pytest.raises(SceneError, match=r"s\.yaml:\d+:10: shaders: 'loop' does not exist"):
        session.load(scene_with(tmp_path, "loop"))


def test_an_existing_shaders_folder_renders(tmp_path, session):
    (tmp_path / "u").mkdir()
    scene = session.load(scene_with(tmp_path, "u"))
    session.frame.prepare(scene)
    assert session.render(scene).shape == (32, 32, 4)


def test_watching_a_shaders_tree_watches_each_folder_alone(tmp_path, monkeypatch):
    """A ``shaders:`` folder with a deep tree: the watcher is given the scene's folder, the user
    folder and where its overrides would go, each non-recursively, not the tree."""
    import watchfiles

    from lighthouse.live.deps import watch_folders
    from lighthouse.live.renderer import LiveRenderer
    from lighthouse.live.watch import watch

    tree = tmp_path / "tree"
    for i in range(30):
        deep = tree.joinpath(*[f"d{i}"] * 4)
        deep.mkdir(parents=True)
        (deep / "x.glsl").write_text("float x;\n")
    (tree / "lib").mkdir()
    scene = scene_with(tmp_path, "tree")
    calls = []

    def fake_watch(*paths, **kwargs):
        calls.append((paths, kwargs))
        yield from ()  # stopped at once

    monkeypatch.setattr(watchfiles, "watch", fake_watch)
    live = LiveRenderer(scene, tmp_path / "out.png")
    try:
        assert live.update().ok
        watch(live, lambda outcome: None)
        folders = watch_folders(live.files(), live.glsl_dirs())
    finally:
        live.close()
    ((paths, kwargs),) = calls
    assert kwargs["recursive"] is False
    builtin = builtin_glsl_dir().resolve()
    given = {Path(p) for p in paths}
    assert given == folders
    assert given - {d for d in given if builtin == d or builtin in d.parents} == {
        tmp_path.resolve(),
        tree.resolve(),
        (tree / "lib").resolve(),  # where an override of a built-in lib/ chunk would appear
    }
    assert not any("d0" in p.parts for p in given)


def test_an_override_folder_not_made_yet_is_watched_through_its_nearest_parent(tmp_path):
    from lighthouse.live.deps import watch_folders

    builtin = builtin_glsl_dir().resolve()
    user = tmp_path / "u"
    user.mkdir()
    used = {builtin / "lib" / "blinn_phong.glsl", builtin / "forward.frag"}
    assert watch_folders(used, {user}) == {builtin, builtin / "lib", user}
    (user / "lib").mkdir()
    assert watch_folders(used, {user}) == {builtin, builtin / "lib", user, user / "lib"}


def test_an_override_in_a_folder_made_while_watching_is_picked_up(tmp_path, monkeypatch):
    """Nothing recurses: glsl/outline/ does not exist, so glsl/ is watched alone; making the folder
    moves the watcher on to it, and an override saved in it right away recompiles the outline."""
    from tests.live.watcher import ROOT, Watcher

    monkeypatch.setenv("PYTHONPATH", os.pathsep.join(filter(None, [str(ROOT), os.environ.get("PYTHONPATH")])))
    outline = "outline={method: hull, width: 4, color: [0, 0, 1]}"
    with Watcher(tmp_path, "--set", outline) as w:
        w.rendered()
        w.watching()
        blue = np.asarray(Image.open(w.out).convert("RGB")).astype(int)
        assert ((blue[..., 2] > 200) & (blue[..., 1] < 50)).sum() > 50  # the outline, blue
        (w.dir / "glsl" / "outline").mkdir()
        solid = (builtin_glsl_dir() / "outline" / "solid.frag").read_text()
        assert "vec4(u_color, 1.0)" in solid
        w.write(
            w.dir / "glsl" / "outline" / "solid.frag", solid.replace("vec4(u_color, 1.0)", "vec4(0, 1, 0, 1)")
        )
        assert "1 program(s) compiled" in w.rendered("solid.frag")
        green = np.asarray(Image.open(w.out).convert("RGB")).astype(int)
        assert ((green[..., 1] > 200) & (green[..., 2] < 50)).sum() > 50  # the override's colour
        assert w.stop() == 0
