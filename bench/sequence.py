"""``make bench``: what a frame of an animation costs (render --frames), against a still.

Measures, for the world scene's animation (scenes/world.yaml, its light rig turning; 320x240):
  scene      building frame k's scene from the file read once (the animated values applied as
             --set applies them, validated) against loading the file with the same --set per frame;
  frame      a sequence frame in one warm session (scene, resolve, draw with the 8-bit encoding)
             against a warm still render of one resolved scene (draw alone): the sequence's overhead;
  sequence   render --frames 0:N to PNG files and to an MP4, per frame, after the process's start
             (a run of one frame subtracted).
Medians; every figure measured in this run. Writes bench/results/sequence.json.
"""

from __future__ import annotations

import json
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
SCENE = ROOT / "scenes" / "world.yaml"
SIZE = ["render.size=[320, 240]"]
FRAMES = 48


def _median_ms(fn, runs: int) -> float:
    times = []
    for k in range(runs):
        t = time.perf_counter()
        fn(k)
        times.append(time.perf_counter() - t)
    return statistics.median(times) * 1000


def in_process() -> dict:
    from lighthouse.frame import Renderer
    from lighthouse.scene import load_scene
    from lighthouse.scene.load import Frames
    from lighthouse.scene.resolve import resolve

    frames = Frames.read(SCENE, SIZE)
    track = frames.timeline.tracks[0]
    build_ms = _median_ms(lambda k: frames.frame(k % FRAMES), FRAMES)
    angle = lambda k: track.at(frames.timeline.time_of(k % FRAMES))[1]  # noqa: E731
    reload_ms = _median_ms(
        lambda k: load_scene(SCENE, [*SIZE, f"objects.rig.rotate=[0, {angle(k)!r}, 0]"]), FRAMES
    )
    with Renderer() as session:
        still = resolve(frames.frame(0), session.resources)
        encode = (still.render.encoding, False)
        for _ in range(3):  # programs compiled, llvmpipe's JIT warm
            session.draw(still, encode=encode)
        draw_ms = _median_ms(lambda k: session.draw(still, encode=encode), FRAMES)

        def frame(k: int) -> None:
            session.draw(resolve(frames.frame(k % FRAMES), session.resources), encode=encode)

        frame_ms = _median_ms(frame, FRAMES)
        compiled = session.stats["programs_compiled"]
    return {
        "scene_build_ms": build_ms,
        "scene_reload_ms": reload_ms,
        "still_draw_ms": draw_ms,
        "sequence_frame_ms": frame_ms,
        "overhead_ratio": frame_ms / draw_ms,
        "programs_compiled": compiled,
    }


def _wall(args: list[str]) -> float:
    t = time.perf_counter()
    subprocess.run([sys.executable, "-m", "lighthouse", *args], check=True, capture_output=True)
    return time.perf_counter() - t


def command_line() -> dict:
    out = {}
    with tempfile.TemporaryDirectory() as tmp:
        size = ["--size", "320x240"]
        for name, target in (("png", f"{tmp}/frames/"), ("mp4", f"{tmp}/world.mp4")):
            one = statistics.median(
                _wall(["render", str(SCENE), "--frames", "0:1", "-o", target, *size]) for _ in range(3)
            )
            many = statistics.median(
                _wall(["render", str(SCENE), "--frames", f"0:{FRAMES}", "-o", target, *size])
                for _ in range(3)
            )
            out[f"{name}_per_frame_ms"] = (many - one) / (FRAMES - 1) * 1000
    return out


def main() -> None:
    result = {"scene": str(SCENE.relative_to(ROOT)), "size": [320, 240], "frames": FRAMES}
    result.update(in_process())
    result.update(command_line())
    for key, value in result.items():
        print(f"{key:22} {value:.2f}" if isinstance(value, float) else f"{key:22} {value}")
    out = ROOT / "bench" / "results" / "sequence.json"
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(json.dumps(result, indent=2) + "\n")
    print(out)


if __name__ == "__main__":
    main()
