"""Measuring one configuration: compile time apart, then warm frames (the passes synced with
finish(), the whole frame with readback, and the timer query), and the error against the exact
reference (cached: it depends on neither precision nor tessellation)."""

from __future__ import annotations

import time
from dataclasses import dataclass

import numpy as np

from lighthouse.exact.scene import reference_image
from lighthouse.metrics import error_stats
from lighthouse.scene import resolve, scene_from_text

WARMUP, FRAMES = 2, 7


@dataclass
class Measurement:
    triangles: int
    compile_ms: float
    draw_ms: float  # median: the passes, synced (the rendering cost)
    draw_p10_ms: float
    draw_p90_ms: float
    frame_ms: float  # median: the whole frame, readback included
    gpu_ms: float  # median of the timer query (on llvmpipe it misses the threaded rasterising)
    rmse_steps: float | None = None
    max_steps: float | None = None
    frac_over_step: float | None = None
    coverage_mismatch: float | None = None
    flip: float | None = None  # NVIDIA FLIP against the reference, where asked (bench --flip)


class Measurer:
    def __init__(self, session, frames: int = FRAMES, flip: bool = False) -> None:
        self.session = session
        self.frames = frames
        self.flip = flip
        self._refs: dict[str, object] = {}

    def reference(self, scene, key: str):
        if key not in self._refs:
            self._refs[key] = reference_image(scene)
        return self._refs[key]

    def measure_text(self, text: str, ref_key: str | None) -> Measurement:
        return self.measure(resolve(scene_from_text(text), self.session.resources), ref_key)

    def measure(self, scene, ref_key: str | None = None) -> Measurement:
        frame = self.session.frame
        before = frame.programs.stats["programs_compiled"]
        t = time.perf_counter()
        frame.prepare(scene)
        compile_ms = (
            (time.perf_counter() - t) * 1000 if frame.programs.stats["programs_compiled"] > before else 0.0
        )
        drawn = frame.draw(scene, coverage=True)  # for the error, from a warm-up frame
        image, coverage = drawn.image, drawn.coverage > 0
        for _ in range(WARMUP - 1):
            frame.draw(scene, timing=True)
        draw, whole, gpu = [], [], []
        for _ in range(self.frames):
            t = time.perf_counter()
            timed = frame.draw(scene, timing=True)
            whole.append(time.perf_counter() - t)
            draw.append(timed.draw_s)
            gpu.append(timed.gpu_ns / 1e9)
        ms = lambda xs, q=50: float(np.percentile(xs, q) * 1000)  # noqa: E731
        m = Measurement(
            sum(n.mesh.triangles for n in scene.nodes),
            compile_ms,
            ms(draw),
            ms(draw, 10),
            ms(draw, 90),
            ms(whole),
            ms(gpu),
        )
        if ref_key is not None:
            ref = self.reference(scene, ref_key)
            s = error_stats(
                image, ref.rgba, coverage, ref.mask, expected_objects=ref.object_index, flip=self.flip
            )
            m.rmse_steps, m.max_steps, m.flip = s.rmse_steps, s.max_steps, s.flip
            m.frac_over_step, m.coverage_mismatch = s.frac_over_step, s.coverage_mismatch
        self.session.frame.retain(scene)  # long sweeps must not keep every mesh
        return m


def interleaved_ms(session, scenes: dict, rounds: int) -> dict[str, float]:
    """Median synced draw time (ms) of each resolved scene, compiled first, the scenes interleaved
    round by round so that drift on a shared machine hits every one alike."""
    import statistics

    for sc in scenes.values():  # compile and JIT outside the timing
        session.draw(sc)
    times: dict[str, list[float]] = {k: [] for k in scenes}
    for _ in range(rounds):
        for k, sc in scenes.items():
            times[k].append(session.draw(sc, timing=True).draw_s * 1000)
    return {k: statistics.median(v) for k, v in times.items()}
