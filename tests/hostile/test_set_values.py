"""The same hostile values through --set and --vary: located at the option."""

from __future__ import annotations

from tests.hostile.harness import assert_one_located_error, batch, lighthouse


def test_nesting_1000_deep_in_a_set_value(tmp_path):
    run = batch(tmp_path, "good_a.yaml", "--set", "x=" + "[" * 1000 + "]" * 1000)
    # every scene gets the override: three errors, each located at the option, none internal
    assert run.code == 2 and len(run.errors()) == 3
    assert all(e.startswith("error: --set x:1:") and "nested deeper than 64" in e for e in run.errors())


def test_a_control_character_in_a_set_value(tmp_path):
    run = batch(tmp_path, "good_a.yaml", "--set", "objects[0].name=a\x01")
    assert run.code == 2 and len(run.errors()) == 3
    assert all("control character #x0001" in e for e in run.errors()), run.err


def test_nesting_1000_deep_in_a_vary_value(tmp_path):
    (tmp_path / "s.yaml").write_text("render: {size: [16, 16]}\nobjects: [{mesh: sphere}]\n")
    run = lighthouse("compare", "s.yaml", "--vary", "x=" + "[" * 1000 + "]" * 1000, cwd=tmp_path)
    assert run.code == 2 and len(run.errors()) == 1, run.err
    assert (
        run.errors()[0].startswith("error: --vary x: cannot read the values")
        and "nested deeper" in run.err[0]
    )


def test_one_bad_scene_in_a_batch_is_located(tmp_path):
    (tmp_path / "bad.yaml").write_text("objects: [{mesh: sphere, translate: [0, 1e39, 0]}]\n")
    run = batch(tmp_path, "bad.yaml")
    assert_one_located_error(run, tmp_path, 2, "beyond float32", "bad.yaml:1:")
