"""The animated scene the sequence tests share, and how they render a frame and a still."""

from __future__ import annotations

from pathlib import Path

import numpy as np
from PIL import Image

from tests.helpers import run_cli

# frame k is at k / 4 s; the still is the same scene without time: and animate:
STILL = """\
camera: {position: [0, 1.5, 5], target: [0, 0, 0], fov: 40}
lights: [{type: point, position: [2, 2, 3], color: [1, 1, 1]}]
objects:
  - {name: rig, mesh: null, rotate: [0, 0, 0]}
  - {name: arm, mesh: cube, parent: rig, translate: [1, 0, 0], scale: 0.6, material: {color: [0.8, 0.8, 0.8]}}
  - {name: ball, mesh: sphere, translate: [-1, 0, 0], scale: 0.7}
render: {size: [48, 32]}
"""
CLOCK = "time: {fps: 4, duration: 2}\n"


def pixels(path: Path) -> np.ndarray:
    with Image.open(path) as im:
        return np.asarray(im.convert("RGB"))


def write(tmp_path: Path, animate: str, name: str = "anim") -> Path:
    path = tmp_path / f"{name}.yaml"
    path.write_text(STILL + CLOCK + "animate:\n" + animate)
    return path


def render_frame(scene: Path, k: int, out: Path) -> np.ndarray:
    assert run_cli("render", str(scene), "--frames", f"{k}:{k + 1}", "-o", f"{out}/") == 0
    return pixels(out / f"{scene.stem}.{k:04d}.png")


def render_still(tmp_path: Path, key: str, value: str) -> np.ndarray:
    still = tmp_path / "still.yaml"
    still.write_text(STILL)
    out = tmp_path / "still.png"
    assert run_cli("render", str(still), "--set", f"{key}={value}", "-o", str(out)) == 0
    return pixels(out)
