"""Include resolution, the #define prefix, and compile errors mapped back to glsl/file:line."""

from __future__ import annotations

from pathlib import Path

import pytest

from lighthouse.errors import ShaderError
from lighthouse.gpu.programs import ProgramCache
from lighthouse.shaders import FORWARD_STAGES, assemble, builtin_glsl_dir
from lighthouse.shaders.features import Features


@pytest.fixture(autouse=True)
def _from_the_roots_folder(tmp_path, monkeypatch):
    """Run from the folder holding the tests' GLSL roots: a file of yours is named from the working
    folder (shaders/assemble.py display_path), so these read as the roots' names, u/..., glsl/..."""
    monkeypatch.chdir(tmp_path)


FEATURES = Features("blinn-phong", "fragment", "world", False, False, (("point", 1),))


def write(root: Path, files: dict[str, str]) -> Path:
    for name, text in files.items():
        (root / name).parent.mkdir(parents=True, exist_ok=True)
        (root / name).write_text(text)
    return root


def test_version_then_defines_then_sources_each_file_once(tmp_path):
    root = write(
        tmp_path / "glsl",
        {
            "main.frag": '#include "lib/a.glsl"\n#include "lib/b.glsl"\nvoid main() {}\n',
            "lib/a.glsl": '#include "b.glsl"\nfloat a;\n',  # relative to lib/
            "lib/b.glsl": "float b;\n",
        },
    )
    src = assemble("main.frag", {"USE_X": None, "NUM_Y": 3}, (root,))
    lines = src.source.splitlines()
    assert lines[:3] == ["#version 330 core", "#define USE_X", "#define NUM_Y 3"]
    assert src.source.count("float b;") == 1  # included twice, emitted once
    assert [p.name for p in src.files] == ["main.frag", "a.glsl", "b.glsl"]


def test_include_cycle_names_its_chain(tmp_path):
    root = write(
        tmp_path / "glsl",
        {
            "main.frag": '#include "x.glsl"\n',
            "x.glsl": '#include "y.glsl"\n',
            "y.glsl": '#include "x.glsl"\n',
        },
    )
    with pytest.raises(
        ShaderError,
        match=r"glsl/y.glsl:1: #include cycle: glsl/main.frag -> glsl/x.glsl -> "
        r"glsl/y.glsl -> glsl/x.glsl",
    ):
        assemble("main.frag", {}, (root,))


def test_missing_include_is_located(tmp_path):
    root = write(tmp_path / "glsl", {"main.frag": 'float a;\n#include "nope.glsl"\n'})
    with pytest.raises(ShaderError, match=r'^glsl/main.frag:2: #include "nope.glsl" not found$'):
        assemble("main.frag", {}, (root,))


def test_user_directory_overrides_a_builtin_chunk_by_name(tmp_path):
    user = write(tmp_path / "myglsl", {"lib/phong.glsl": "// mine\n"})
    src = assemble("forward.frag", FEATURES.defines(), (user, builtin_glsl_dir()))
    assert user / "lib" / "phong.glsl" in src.files and "// mine" in src.source


def test_compile_error_names_the_original_file_and_line_through_includes(session, tmp_path):
    text = (builtin_glsl_dir() / "lib" / "blinn_phong.glsl").read_text().splitlines()
    line = next(i for i, t in enumerate(text, 1) if "vec3 H =" in t)
    text[line - 1] += " this is not glsl;"
    user = write(tmp_path / "glsl", {"lib/blinn_phong.glsl": "\n".join(text) + "\n"})
    ctx = session.frame.ctx
    cache = ProgramCache(ctx, (user, builtin_glsl_dir()))
    session.frame.gpu.use()
    with pytest.raises(ShaderError) as info:
        cache.get(FORWARD_STAGES, FEATURES.defines())
    message = str(info.value)
    first = message.splitlines()[0]
    assert first.startswith(f"glsl/lib/blinn_phong.glsl:{line}: ") and "fragment shader" in first
    assert f"> {line:4d} | " in message  # the offending source line, marked
    assert "MODEL_BLINN_PHONG" in message  # the active defines are part of the report


def test_every_builtin_program_compiles(session):
    ctx = session.frame.ctx
    cache = ProgramCache(ctx)
    combos = [
        Features(m, p, s, two, ortho, (("point", n), ("directional", d), ("spot", sp)))
        for m in ("lambert", "half-lambert", "phong", "blinn-phong")
        for p in ("face", "vertex", "fragment")
        for s, n, d, sp, two, ortho in (
            ("world", 1, 0, 0, False, False),
            ("object", 2, 1, 1, True, True),
            ("eye", 0, 0, 3, True, False),
            ("world", 0, 0, 0, False, False),
        )
    ]
    session.frame.gpu.use()
    for f in combos:
        cache.get(FORWARD_STAGES, f.defines())
    assert cache.stats["programs_compiled"] == len({f.key for f in combos})
    cache.release()
