"""A custom model's file in the assembled program: its errors name it at its own lines (through an
include of its own, too), its includes resolve beside it and then in glsl/, it cannot override a
built-in chunk by name, and two files (or one edited) never share a cached program."""

from __future__ import annotations

import numpy as np
import pytest

from lighthouse.cli import main
from lighthouse.scene import resolve, scene_from_text
from lighthouse.shaders import assemble, program_features

GOOD = (
    "vec3 custom_direct(vec3 N, vec3 L, vec3 V, vec3 radiance, vec3 albedo) {\n"
    "    return radiance * albedo * max(dot(N, L), 0.0);\n"
    "}\n"
    "vec3 custom_ambient(vec3 N, vec3 V, vec3 albedo) { return vec3(0.0); }\n"
)


def scene_file(tmp_path, glsl: str = "model.glsl", space: str = "world", precision: str = "fragment"):
    path = tmp_path / "s.yaml"
    path.write_text(
        "lights: [{type: directional, direction: [0, 0, -1]}]\n"
        "objects: [{mesh: sphere, detail: 8}]\n"
        f"shading: {{model: custom, glsl: {glsl}, space: {space}, precision: {precision}}}\n"
        "render: {size: [32, 32]}\n"
    )
    return path


def run(args, capsys) -> tuple[int, str]:
    with pytest.raises(SystemExit) as info:
        main(args)
    return info.value.code, capsys.readouterr().err


@pytest.mark.parametrize(
    ("space", "precision"), [("world", "fragment"), ("eye", "vertex"), ("screen", "face")]
)
def test_a_compile_error_names_the_file_and_its_own_line(tmp_path, capsys, space, precision):
    (tmp_path / "model.glsl").write_text(GOOD.replace("max(dot(N, L), 0.0);", "max(dot(N, L), 0.0) +;"))
    code, err = run(
        [
            "render",
            str(scene_file(tmp_path, space=space, precision=precision)),
            "-o",
            str(tmp_path / "o.png"),
        ],
        capsys,
    )
    first = err.splitlines()[0]
    assert code == 1 and first.startswith(f"error: {tmp_path.resolve()}/model.glsl:2: "), err
    assert "> " + "   2 | " in err  # the offending line of the user's file, marked


def test_an_error_in_a_file_the_model_includes_names_that_file(tmp_path, capsys):
    (tmp_path / "helpers.glsl").write_text(
        "// helpers\nfloat lit(vec3 N, vec3 L) { return max(dot(N, L), 0.0) }\n"
    )
    (tmp_path / "model.glsl").write_text('#include "helpers.glsl"\n' + GOOD)
    code, err = run(["render", str(scene_file(tmp_path)), "-o", str(tmp_path / "o.png")], capsys)
    assert code == 1 and err.splitlines()[0].startswith(f"error: {tmp_path.resolve()}/helpers.glsl:2: "), err


def test_includes_resolve_beside_the_file_then_in_glsl_and_override_nothing(tmp_path):
    (tmp_path / "lib").mkdir()
    (tmp_path / "lib" / "mine.glsl").write_text("float mine() { return 1.0; }\n")
    # A file named as a built-in chunk beside the model: the built-in programs never take it.
    (tmp_path / "lib" / "lambert.glsl").write_text("this is not glsl\n")
    (tmp_path / "model.glsl").write_text('#include "lib/mine.glsl"\n#include "lib/serialize.glsl"\n' + GOOD)
    scene = resolve(scene_from_text(scene_file(tmp_path).read_text(), str(tmp_path / "s.yaml")))
    f = program_features(scene, scene.nodes[0])
    src = assemble("forward.frag", f.defines(), None, f.model_path)
    names = {p.name for p in src.files}
    assert (tmp_path / "lib" / "mine.glsl").resolve() in src.files and "model.glsl" in names
    assert (tmp_path / "lib" / "lambert.glsl").resolve() not in src.files
    assert "float mine()" in src.source and "CUSTOM_MODEL_FILE" in src.source
    plain = assemble("forward.frag", f.defines(), None, None)
    # No model file: the include is nothing (and the program, with MODEL_CUSTOM, would not link).
    assert "return radiance * albedo" not in plain.source and "model.glsl" not in {
        p.name for p in plain.files
    }


def test_two_files_and_an_edited_file_are_different_programs(session, tmp_path):
    def render(text: str):
        (tmp_path / "model.glsl").write_text(text)
        scene = resolve(scene_from_text(scene_file(tmp_path).read_text(), str(tmp_path / "s.yaml")))
        return session.render(scene), program_features(scene, scene.nodes[0]).key

    first, key1 = render(GOOD)
    second, key2 = render(GOOD.replace("return vec3(0.0); }", "return vec3(0.5); }"))
    assert key1 != key2
    assert np.abs(second - first)[..., :3].max() == pytest.approx(0.5, abs=1e-6)  # not the first's program


def test_a_compile_error_names_your_file_as_a_path_from_where_you_are(tmp_path, capsys, monkeypatch):
    """Relative to the working folder when the file is inside it, else absolute (above): a name
    relative to the scene's GLSL root alone opened nothing from either (issue #25)."""
    (tmp_path / "model.glsl").write_text(GOOD.replace("max(dot(N, L), 0.0);", "max(dot(N, L), 0.0) +;"))
    scene = scene_file(tmp_path)
    monkeypatch.chdir(tmp_path.parent)
    code, err = run(["render", str(scene), "-o", str(tmp_path / "o.png")], capsys)
    assert code == 1 and err.splitlines()[0].startswith(f"error: {tmp_path.name}/model.glsl:2: "), err
    monkeypatch.chdir(tmp_path)
    code, err = run(["render", str(scene), "-o", str(tmp_path / "o.png")], capsys)
    assert code == 1 and err.splitlines()[0].startswith("error: model.glsl:2: "), err
