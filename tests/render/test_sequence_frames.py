"""An animation's frames elsewhere than render: compare --vary time lays them side by side, each
against its own exact reference; the API renders a frame or a time as render --frames does."""

from __future__ import annotations

import numpy as np
import pytest

from lighthouse.scene.resolve import resolve
from tests.helpers import run_cli
from tests.render.sequences import pixels

BALL = """\
time: {fps: 4, duration: 1}
camera: {position: [0, 0, 5], target: [0, 0, 0], fov: 40}
lights: [{type: point, position: [2, 2, 3]}]
objects: [{name: ball, mesh: sphere, detail: 24}]
render: {size: [48, 48]}
animate:
  - {key: objects.ball.translate, keys: [[0, [-0.8, 0, 0]], [1, [0.8, 0, 0]]]}
  - {key: objects.ball.material.color, keys: [[0, [0.9, 0.9, 0.9]], [1, [0.9, 0.1, 0.1]]], ease: smooth}
"""


def test_compare_vary_time_lays_out_the_frames_each_against_its_own_reference(tmp_path, session):
    from lighthouse.exact.scene import reference_image
    from lighthouse.jobs.sweep import sweep
    from lighthouse.metrics import error_stats
    from lighthouse.scene.load import Frames

    scene = tmp_path / "ball.yaml"
    scene.write_text(BALL)
    result = sweep(session, scene, ["time=0,0.5,1"], [], True, False, None)
    assert [c.settings for c in result.cells.values()] == [{"time": t} for t in ("0", "0.5", "1")]
    for (i,), cell in result.cells.items():
        frame = resolve(Frames.read(scene).at([0, 0.5, 1][i]), session.resources)
        assert np.array_equal(cell.image, session.draw(frame).image)  # the frame at that time
        # against its own reference, within the tessellation's error at detail 24: a few pixels over a step
        assert (
            cell.stats.max_steps <= 3
            and cell.stats.frac_over_step < 0.05
            and cell.stats.coverage_mismatch < 0.005
        )
    first = reference_image(resolve(Frames.read(scene).at(0.0), session.resources))
    last = result.cells[(2,)]
    moved = error_stats(last.image, first.rgba, last.coverage, first.mask)
    assert moved.coverage_mismatch > 0.05  # time 0's reference is not time 1's: each cell had its own


def test_the_api_renders_a_frame_or_a_time(tmp_path):
    import lighthouse

    scene = tmp_path / "ball.yaml"
    scene.write_text(BALL)
    assert run_cli("render", str(scene), "--frames", "3:4", "-o", f"{tmp_path}/f/") == 0
    png = pixels(tmp_path / "f" / "ball.0003.png")
    assert np.array_equal(lighthouse.render(scene, frame=3).rgba8(), png)
    assert np.array_equal(lighthouse.render(str(scene), time=0.75).rgba8(), png)
    assert not np.array_equal(lighthouse.render(scene).rgba8(), png)  # frame 0 differs
    with pytest.raises(lighthouse.SceneError, match=r"time: time= needs the scene's time:"):
        lighthouse.render("objects: [{mesh: sphere}]", time=1)
