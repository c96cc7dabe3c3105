"""Area lights the shaders cannot compute in float32, refused at the key that made them so before
anything renders, and the largest they accept rendering finite. Before, a rect light of size 1e38
rendered NaN ('render holds NaN or Inf', exit 1); a square of side 3e19 did, and a white one of
intensity 2e38, both within float32 as numbers."""

from __future__ import annotations

import numpy as np
import pytest

from lighthouse import limits
from lighthouse.errors import SceneError
from lighthouse.scene import scene_from_text
from lighthouse.scene.lights import world_light
from lighthouse.scene.lights.area import AREA_SOLID_ANGLE
from lighthouse.scene.lights.disk import DiskLight
from lighthouse.scene.lights.rect import RectLight
from tests.hostile.harness import assert_one_located_error, batch, lighthouse

FRAME = "position: [0, 0, 3], direction: [0, 0, -1], up: [0, 1, 0]"
BRIGHTEST = limits.FLOAT32_MAX / AREA_SOLID_ANGLE


def scene(light: str, model: str = "phong", method: str = "representative") -> str:
    return (
        f"render: {{size: [24, 24], format: exr}}\nshading: {{model: {model}, area_method: {method}}}\n"
        "objects: [{mesh: sphere, material: {shininess: 0}}, {mesh: plane, translate: [0, -1, 0], scale: 5}]\n"
        f"lights:\n  - {{{light}, {FRAME}}}\n"
    )


@pytest.mark.parametrize(
    "light, key",
    [
        (f"type: rect, size: [{limits.MAX_AREA_LIGHT_SIZE:g}, 1]", "size"),
        (f"type: disk, radius: {limits.MAX_AREA_LIGHT_SIZE / 2:g}", "radius"),
        (f"type: rect, size: [10, 10], intensity: {BRIGHTEST * 0.999:.7g}", "intensity"),
    ],
)
def test_area_light_bounds_at_and_past_the_limit(light, key):
    scene_from_text(scene(light))
    past = light.replace(f"{limits.MAX_AREA_LIGHT_SIZE:g}", f"{limits.MAX_AREA_LIGHT_SIZE * 1.01:g}")
    past = past.replace(f"{limits.MAX_AREA_LIGHT_SIZE / 2:g}", f"{limits.MAX_AREA_LIGHT_SIZE / 2 * 1.01:g}")
    past = past.replace(f"{BRIGHTEST * 0.999:.7g}", f"{BRIGHTEST * 1.001:.7g}")
    with pytest.raises(SceneError, match=rf":5:\d+: lights\[0\]\.{key}: "):
        scene_from_text(scene(past))


@pytest.mark.parametrize(
    "light",
    [
        f"type: rect, size: [{limits.MAX_AREA_LIGHT_SIZE:g}, {limits.MAX_AREA_LIGHT_SIZE:g}]",
        f"type: disk, radius: {limits.MAX_AREA_LIGHT_SIZE / 2:g}",
        f"type: rect, size: [40, 40], intensity: {BRIGHTEST * 0.999:.7g}",
    ],
)
def test_the_largest_area_lights_accepted_render_finite(tmp_path, light):
    """Each model and specular method, through the CLI: the render's finiteness check (exit 1 on a
    NaN) passes for every scene of the batch."""
    names = []
    for model in ("lambert", "phong", "blinn-phong", "half-lambert", "cel", "gooch"):
        for method in ("representative", "sampled"):
            names.append(f"{model}_{method}.yaml")
            (tmp_path / names[-1]).write_text(scene(light, model, method))
    run = lighthouse("render", *names, "-o", "out/", cwd=tmp_path)
    assert run.code == 0 and not run.errors(), run.err
    assert len(list((tmp_path / "out").glob("*.exr"))) == len(names)


def test_the_issues_rect_light_is_refused_at_its_size(tmp_path):
    (tmp_path / "s.yaml").write_text(
        "objects: [{mesh: plane, rotate: [90, 0, 0]}]\n"
        f"lights:\n  - {{type: rect, size: [1e38, 2], {FRAME}}}\n"
    )
    run = batch(tmp_path, "s.yaml")
    assert_one_located_error(run, tmp_path, 2, "over the limit of 1e+18", "s.yaml:3:24: lights[0].size: ")


def test_a_parents_scale_counts_in_the_world_size():
    """The world light carries the parent's stretch of its axes: a size within the limit, under a
    scale of 10, is past it (resolve holds the world light to the same check)."""
    parent = np.diag([10.0, 10.0, 10.0, 1.0])
    size = limits.MAX_AREA_LIGHT_SIZE / 5
    rect = RectLight(size=(size, 1.0), direction=(0.0, 0.0, -1.0), up=(0.0, 1.0, 0.0))
    assert world_light(rect, None).limit_problem(False) is None
    key, why = world_light(rect, parent).limit_problem(True)
    assert key == "size" and "its longer side under its parent's scale is 2e+18 world units" in why
    disk = DiskLight(radius=size / 2, direction=(0.0, 0.0, -1.0), up=(0.0, 1.0, 0.0))
    assert world_light(disk, None).limit_problem(False) is None
    assert world_light(disk, parent).limit_problem(True)[0] == "radius"
