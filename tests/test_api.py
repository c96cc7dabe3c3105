"""The Python API (lighthouse/api.py, issue #13): a path, a YAML string and a dict render the CLI's
exact pixels; the image's arrays, PNG bytes, saving and notebook display; located errors with their
fields; sessions; the reference; and the CLI's start-up stays free of it."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from PIL import Image as PILImage

import lighthouse
from tests.helpers import run_cli

ROOT = Path(__file__).parents[1]
TEXT = """
lights: [{type: point, position: [2, 2, 3]}]
objects: [{mesh: meshes/teapot.obj, material: {color: [0.8, 0.3, 0.2]}}]
render: {size: [96, 72], background: [0.1, 0.2, 0.3, 0.5]}
"""


def cli_png(tmp_path: Path, scene: Path) -> np.ndarray:
    out = tmp_path / "cli.png"
    assert run_cli("render", str(scene), "-o", str(out)) == 0
    with PILImage.open(out) as im:
        return np.asarray(im)


def test_a_path_a_string_and_a_dict_give_the_clis_exact_pixels(tmp_path):
    import yaml

    (tmp_path / "meshes").mkdir()
    (tmp_path / "meshes" / "teapot.obj").write_bytes((ROOT / "scenes" / "meshes" / "teapot.obj").read_bytes())
    scene = tmp_path / "s.yaml"
    scene.write_text(TEXT)
    expected = cli_png(tmp_path, scene)
    assert expected.shape == (72, 96, 4)  # a transparent background: RGBA
    from_path = lighthouse.render(scene)
    from_string = lighthouse.render(TEXT, base_dir=tmp_path)
    from_dict = lighthouse.render(yaml.safe_load(TEXT), base_dir=tmp_path)
    for image in (from_path, from_string, from_dict):
        assert np.array_equal(image.rgba8(), expected)
        assert image.array.dtype == np.float32 and image.array.shape == (72, 96, 4)
    assert np.array_equal(from_path.array, from_dict.array)
    assert from_dict.settings["render"]["size"] == [96, 72]


def test_the_image_saves_shows_and_covers(tmp_path):
    image = lighthouse.render(
        "objects: [{mesh: sphere}]\nrender: {size: [40, 30]}\n", set={"objects[0].material.color": [0, 1, 0]}
    )
    saved = image.save(tmp_path / "a.png")
    with PILImage.open(saved) as im:
        assert im.size == (40, 30) and np.array_equal(np.asarray(im), image.rgba8())
        assert "lighthouse:scene" in im.info  # the settings, as render writes them
    exr = image.save(tmp_path / "a.exr")
    assert exr.read_bytes()[:4] == b"\x76\x2f\x31\x01"
    png = image._repr_png_()
    assert png[:8] == b"\x89PNG\r\n\x1a\n"
    assert image.rgba8()[15, 20, 1] > 100 and image.rgba8()[15, 20, 0] == 0  # green, from set=
    cov = image.coverage
    assert cov.shape == (30, 40) and cov[15, 20] == 1.0 and cov[0, 0] == 0.0
    assert image.to_pil().mode == "RGB" and repr(image) == "<lighthouse.Image 40x30>"


def test_errors_are_located():
    with pytest.raises(lighthouse.SceneError) as exc:
        lighthouse.render("objects:\n  - {mesh: sphere, scale: -1}\n")
    e = exc.value
    assert (e.line, e.col, e.key) == (2, 27, "objects[0].scale") and e.path == "<string>"
    assert str(e) == "<string>:2:27: objects[0].scale: every scale must be > 0, got -1"
    with pytest.raises(lighthouse.SceneError) as exc:
        lighthouse.render({"objects": [{"mesh": "sphere", "scale": -1}]})
    assert exc.value.key == "objects[0].scale" and exc.value.line is None
    with pytest.raises(lighthouse.SceneError) as exc:
        lighthouse.render("objects: [\n")
    assert exc.value.line == 2 and "invalid YAML" in str(exc.value)
    assert issubclass(lighthouse.SceneError, lighthouse.LighthouseError)
    with pytest.raises(TypeError):
        lighthouse.render(42)


def test_a_session_renders_warm_and_gives_the_reference():
    with lighthouse.Session() as s:
        text = "objects: [{mesh: sphere, detail: 64}]\nrender: {size: [64, 64], background: [0, 0, 0, 0]}\n"
        image = s.render(text, size=(48, 48))
        ref = s.reference(text, size=(48, 48))
        assert image.size == ref.size == (48, 48)
        inside = (ref.coverage > 0) & (image.coverage > 0.999)
        d = np.abs(image.array - ref.array)[inside][:, :3]
        assert (
            inside.mean() > 0.3 and np.sqrt((d**2).mean()) < 0.25 / 255 * 4
        )  # the reference tests' bound, loosely
        second = s.render(text, set=["shading.model=lambert"], size=(48, 48))
        assert not np.array_equal(second.array, image.array)


def test_lighthouse_render_works_whether_or_not_the_package_was_imported():
    code = (
        "import lighthouse, lighthouse.frame.renderer\n"  # the package named render is imported first
        "img = lighthouse.render('objects: [{mesh: cube}]\\nrender: {size: [8, 8]}\\n')\n"
        "print(img.size)\n"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True, cwd=ROOT)
    assert out.stdout.strip() == "(8, 8)"


def test_lighthouse_reference_and_render_work_twice():
    """The exact reference's module was lighthouse/reference.py: its first import (by the first
    call) made ``lighthouse.reference`` the module, and the second call failed; the render package
    was made callable to dodge the same trap. Now no module shares an API function's name (the
    reference is lighthouse/exact/, the frame lighthouse/frame/, the jobs lighthouse/jobs/), so both
    work twice, after every package is imported, with no module rewriting its class."""
    code = (
        "import lighthouse, lighthouse.frame, lighthouse.jobs.batch, lighthouse.exact.rays\n"
        "s = 'objects: [{mesh: sphere}]\\nrender: {size: [8, 8]}\\n'\n"
        "print(lighthouse.reference(s).size, lighthouse.reference(s).size, lighthouse.render(s).size, lighthouse.render(s).size)\n"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=ROOT)
    assert out.stdout.strip() == "(8, 8) (8, 8) (8, 8) (8, 8)", out.stderr
    modules = {p.stem for p in (ROOT / "lighthouse").iterdir()}
    assert modules & set(lighthouse.__all__) == set()


def test_the_command_line_does_not_import_the_api_or_numpy():
    """Start-up pays for neither (numpy alone is about 100 ms here): each command imports them
    when it runs. A module-level import of lighthouse.limits in one command's module once did."""
    code = "import sys; from lighthouse.cli import main; print(sorted({'lighthouse.api', 'numpy'} & set(sys.modules)))"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True, cwd=ROOT)
    assert out.stdout.strip() == "[]"


@pytest.mark.parametrize("name", ["README.md", "docs/python.md"])
def test_the_manuals_python_examples_run_as_written(tmp_path, monkeypatch, capsys, name):
    """Every ```python block of the README and of the API's page, in order, in one namespace, from
    a folder holding the scenes (the examples name scenes/...); what they print is what their
    comments say."""
    import re

    text = (ROOT / name).read_text()
    blocks = re.findall(r"```python\n(.*?)```", text, re.S)
    assert blocks
    (tmp_path / "scenes").symlink_to(ROOT / "scenes")
    monkeypatch.chdir(tmp_path)
    namespace: dict = {}
    for block in blocks:
        exec(compile(block, name, "exec"), namespace)
    printed = capsys.readouterr().out.splitlines()
    commented = [m.strip() for m in re.findall(r"print\(.*\)\s+# (.*)", "\n".join(blocks))]
    assert printed == commented
    assert (tmp_path / "sphere.png").is_file()
    if name == "docs/python.md":
        assert (tmp_path / "lambert.png").is_file()


def test_compare_gives_the_clis_sheet_and_table(tmp_path):
    """lighthouse.compare: the same cells, errors and layout as ``lighthouse compare --json``."""
    import json

    scene = ROOT / "scenes" / "reference_sphere.yaml"
    sheet = lighthouse.compare(
        scene, {"shading.model": ["lambert", "phong"]}, reference=True, diff=True, size=(48, 48)
    )
    out = tmp_path / "cli.png"
    args = ["compare", str(scene), "--vary", "shading.model=lambert,phong", "--reference", "analytic"]
    assert run_cli(*args, "--diff", "--size", "48x48", "--json", "-o", str(out)) == 0
    cli = json.loads(out.with_suffix(".json").read_text())
    strip = lambda t: [{k: v for k, v in c.items() if k != "render_s"} for c in t["cells"]]  # noqa: E731
    assert strip(sheet.table) == strip(cli) and all(c["error"] for c in cli["cells"])
    with PILImage.open(out) as im:
        assert im.size == (sheet.image.shape[1], sheet.image.shape[0])
    assert sheet.save(tmp_path / "api.png").is_file() and sheet._repr_png_()[:4] == b"\x89PNG"
    h, w = sheet.image.shape[:2]
    cells = len(cli["cells"])
    assert repr(sheet) == f"<lighthouse.Sheet {w}x{h}, {cells} cells>"  # not <lighthouse.api.Sheet at 0x...>
    with pytest.raises(TypeError):
        lighthouse.compare("objects: [{mesh: sphere}]", {"shading.model": ["phong"]})


def test_every_exported_name_resolves_to_its_module():
    """Each name of ``lighthouse.__all__`` is found where the lazy table says (a name listed but
    not defined in its module would fail only when first used)."""
    for name in lighthouse.__all__:
        value = getattr(lighthouse, name)
        if name != "__version__":
            assert value.__module__ == f"lighthouse.{lighthouse._HOME[name]}", name
