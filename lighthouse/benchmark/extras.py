"""Timings on one scene, in one run: the cel ramp texture against the lecture's if/else branches
(is branching slow?), and each outline method against none."""

from __future__ import annotations

import statistics

from lighthouse.benchmark.measure import Measurer

SCENE = """
camera: {{position: [0, 0, 3.5]}}
lights: [{{type: directional, direction: [-1, -1, -1]}}]
objects: [{{mesh: icosphere, detail: 4, material: {{color: [0.8, 0.3, 0.2], ks: 0.5, shininess: 24}}}}]
shading: {{model: cel, cel_method: {method}, ramp: {ramp}}}
outline: {outline}
render: {{size: [{size}, {size}]}}
"""
ROUNDS = 3  # configurations measured in turn, so that drift on a shared machine hits all alike


def _interleaved(measurer: Measurer, texts: dict[str, str]) -> dict[str, float]:
    runs: dict[str, list[float]] = {k: [] for k in texts}
    for _ in range(ROUNDS):
        for k, t in texts.items():
            runs[k].append(measurer.measure_text(t, None).draw_ms)
    return {k: statistics.median(v) for k, v in runs.items()}


def cel_methods(measurer: Measurer, size: int = 512) -> dict:
    texts = {}
    for name, ramp in (("4 steps", "{steps: 4}"), ("16 steps", "{steps: 16}")):
        for method in ("ramp", "branches"):
            texts[f"{method}, {name}"] = SCENE.format(method=method, ramp=ramp, outline="null", size=size)
    return {"size": size, "draw_ms": _interleaved(measurer, texts)}


def outline_methods(measurer: Measurer, size: int = 512) -> dict:
    outlines = {
        "none": "null",
        "hull": "{method: hull, width: 3}",
        "wireframe": "{method: wireframe, width: 2}",
        "sobel": "{method: sobel, width: 2}",
        "canny": "{method: canny}",
    }
    texts = {
        k: SCENE.format(method="ramp", ramp="{steps: 4}", outline=o, size=size) for k, o in outlines.items()
    }
    return {"size": size, "draw_ms": _interleaved(measurer, texts)}
