"""An outlined scene against the exact reference (issue #25): the reference draws no outline, so
the outline's ring was the error figures (and nothing said so); now the figures leave out the
pixels the outlines change, each such cell says so, and the footer says why."""

from __future__ import annotations

from pathlib import Path

import numpy as np

import lighthouse
from lighthouse.metrics import error_stats

ROOT = Path(__file__).parents[2]
SCENE = """
camera: {position: [0, 0, 4], target: [0, 0, 0], fov: 40}
lights: [{type: directional, direction: [-1, -1.2, -0.6]}]
objects: [{mesh: sphere, detail: 32, material: {color: [0.85, 0.6, 0.4]}}]
shading: {model: lambert}
outline: {method: hull, width: 3}
render: {background: [1, 1, 1], samples: 1}
"""


def test_the_error_leaves_the_outline_out_and_says_so(tmp_path):
    OUTLINED = tmp_path / "outlined.yaml"
    OUTLINED.write_text(SCENE)
    sheet = lighthouse.compare(OUTLINED, {"shading.precision": ["fragment"]}, reference=True, size=(96, 96))
    (cell,) = sheet.table["cells"]
    assert cell["outline_pixels_left_out"] > 0
    assert any("outlines: the exact reference draws none" in note for note in sheet.content.footnotes)
    # The same scene without its outline, measured as any render is: the figures now match it
    # (measured at 96x96: 0.084 steps RMSE left out, 0.074 with no outline, 69.7 with the ring).
    plain = lighthouse.render(OUTLINED, size=(96, 96), set={"objects[0].outline.method": "none"})
    exact = lighthouse.reference(OUTLINED, size=(96, 96))
    alone = error_stats(plain.array, exact.array)
    assert cell["error"]["rmse_steps"] < 2 * alone.rmse_steps + 0.1
    with_ring = error_stats(lighthouse.render(OUTLINED, size=(96, 96)).array, exact.array)
    assert with_ring.rmse_steps > 4 * cell["error"]["rmse_steps"]  # what the figure was


def test_a_scene_without_outlines_leaves_nothing_out():
    sheet = lighthouse.compare(
        ROOT / "scenes" / "phong_sphere.yaml",
        {"shading.precision": ["fragment"]},
        reference=True,
        size=(64, 64),
    )
    assert sheet.table["cells"][0]["outline_pixels_left_out"] == 0
    assert not any("outlines:" in note for note in sheet.content.footnotes)
    assert np.isfinite(sheet.table["cells"][0]["error"]["rmse_steps"])
