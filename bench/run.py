"""``make bench``: lighthouse's cost against a minimal hand-written ModernGL program, in one run.

Measures, for the reference sphere (scenes/reference_sphere.yaml, 512x512):
  cold start  process start to PNG written, median of several runs, interleaved with the baseline;
  frame time  one frame in a warm process (uniforms, draw, float readback), median after warm-up;
  batch       50 scenes in one process against the same 50 in 50 processes.
Every figure is a ratio measured in the same run, since the machine is shared and noisy.
Writes bench/results/core.json.
"""

from __future__ import annotations

import json
import platform
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
SCENE = ROOT / "scenes" / "reference_sphere.yaml"
LIGHTHOUSE = [sys.executable, "-m", "lighthouse"]
MINIMAL = [sys.executable, str(ROOT / "bench" / "minimal.py")]


def timed(cmd: list[str]) -> float:
    t = time.perf_counter()
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    return time.perf_counter() - t


def cold_start(runs: int, out: Path) -> dict:
    ours, base = [], []
    for _ in range(runs):  # interleaved, so drift on the machine hits both alike
        base.append(timed([*MINIMAL, str(out / "minimal.png")]))
        ours.append(timed([*LIGHTHOUSE, "render", str(SCENE), "-o", str(out / "lighthouse.png")]))
    m_ours, m_base = statistics.median(ours), statistics.median(base)
    return {"lighthouse_s": m_ours, "minimal_s": m_base, "ratio": m_ours / m_base, "runs": runs}


def frame_time(frames: int) -> dict:
    code = (
        "import sys, time, statistics\n"
        "from lighthouse.frame import Renderer\n"
        "s = Renderer(); sc = s.load(sys.argv[1])\n"
        "for _ in range(3): s.render(sc)\n"
        "t = []\n"
        f"for _ in range({frames}):\n"
        "    a = time.perf_counter(); s.render(sc); t.append(time.perf_counter() - a)\n"
        "print(statistics.median(t))\n"
    )
    ours, base = [], []
    for _ in range(3):
        base.append(
            float(
                subprocess.run(
                    [*MINIMAL, "--frames", str(frames)], check=True, capture_output=True, text=True
                ).stdout
            )
        )
        ours.append(
            float(
                subprocess.run(
                    [sys.executable, "-c", code, str(SCENE)], check=True, capture_output=True, text=True
                ).stdout
            )
        )
    m_ours, m_base = statistics.median(ours), statistics.median(base)
    return {"lighthouse_s": m_ours, "minimal_s": m_base, "ratio": m_ours / m_base, "frames": frames}


def batch(count: int, out: Path) -> dict:
    scenes = out / "scenes"
    scenes.mkdir(exist_ok=True)
    text = SCENE.read_text()
    models = ["lambert", "half-lambert", "phong", "blinn-phong"]
    precisions = ["face", "vertex", "fragment"]
    paths = []
    for i in range(count):
        t = text.replace("model: blinn-phong", f"model: {models[i % 4]}")
        t = t.replace("precision: fragment", f"precision: {precisions[i % 3]}")
        t = t.replace("color: [0.8, 0.3, 0.2]", f"color: [0.8, {0.2 + 0.6 * i / count:.3f}, 0.2]")
        t = t.replace("size: [512, 512]", "size: [256, 256]")
        p = scenes / f"scene_{i:02d}.yaml"
        p.write_text(t)
        paths.append(str(p))
    one = timed([*LIGHTHOUSE, "render", *paths, "-o", str(out / "one")])
    many = sum(timed([*LIGHTHOUSE, "render", p, "-o", str(out / "many") + "/"]) for p in paths)
    return {"one_process_s": one, "separate_processes_s": many, "speedup": many / one, "scenes": count}


BATCH_SCENE = """camera: {{position: [0, 0, 3.5], target: [0, 0, 0], fov: 45}}
lights: [{{type: point, position: [2, 2, 3]}}]
objects:
  - {{mesh: icosphere, detail: 3, material: {{color: [0.8, {g:.4f}, 0.2], ka: 0.1, kd: 0.7, ks: 0.5,
     shininess: 32}}}}
shading: {{model: blinn-phong, precision: fragment}}
render: {{size: [512, 512]{extra}}}
"""


def throughput(out: Path, count: int = 100, rounds: int = 3, jobs: tuple[int, ...] = ()) -> dict:
    """Issue #12's aim: ``count`` scenes (512x512, icosphere 3, Blinn-Phong per fragment, sRGB PNG)
    in one ``lighthouse render`` call against bench/minimal_batch.py writing the same with Pillow's
    defaults, process start included on both sides; the PNGs' bytes against the baseline's."""
    scenes = out / "throughput"
    scenes.mkdir(exist_ok=True)
    paths = []
    for i in range(count):
        p = scenes / f"s{i:03d}.yaml"
        p.write_text(BATCH_SCENE.format(g=0.2 + 0.6 * i / count, extra=""))
        paths.append(str(p))
    ours, base, parallel = [], [], {n: [] for n in jobs}
    for _ in range(rounds):  # interleaved, so drift on the machine hits both alike
        base.append(
            timed([sys.executable, str(ROOT / "bench" / "minimal_batch.py"), str(out / "min"), str(count)])
        )
        ours.append(timed([*LIGHTHOUSE, "render", *paths, "-o", str(out / "ours") + "/"]))
        for n in jobs:
            parallel[n].append(
                timed([*LIGHTHOUSE, "render", *paths, "-o", str(out / f"j{n}") + "/", "--jobs", str(n)])
            )
    size = lambda folder: sum(f.stat().st_size for f in (out / folder).glob("*.png"))  # noqa: E731
    m_ours, m_base = statistics.median(ours), statistics.median(base)
    result = {
        "scenes": count,
        "lighthouse_s": m_ours,
        "minimal_s": m_base,
        "ratio": m_ours / m_base,
        "bytes_ratio": size("ours") / size("min"),
    }
    for n, times in parallel.items():
        result[f"jobs_{n}_s"] = statistics.median(times)
        result[f"jobs_{n}_ratio"] = statistics.median(times) / m_base
    return result


def png_levels(out: Path) -> dict:
    """Pillow's zlib levels on one 512x512 render of the batch: ms and bytes (what
    render.png_compression trades)."""
    import numpy as np
    from PIL import Image

    src = next((out / "min").glob("*.png"))
    pixels = np.asarray(Image.open(src))
    rows = {}
    for level in range(10):
        times = []
        for _ in range(3):
            path = out / f"level{level}.png"
            t = time.perf_counter()
            Image.fromarray(pixels).save(path, compress_level=level)
            times.append(time.perf_counter() - t)
        rows[str(level)] = {"ms": 1000 * min(times), "bytes": path.stat().st_size}
    return rows


def machine() -> dict:
    from lighthouse.gpu.context import create_context

    with create_context() as gpu:
        info = gpu.info()
    return {
        "python": platform.python_version(),
        "cpu_count": __import__("os").cpu_count(),
        "platform": platform.platform(),
        "backend": info["backend"],
        "renderer": info["GL_RENDERER"],
        "gl_version": info["GL_VERSION"],
    }


def report(name: str, ours: float, base: float, ratio: float, word: str, aim: str) -> None:
    print(
        f"{name:12s} lighthouse {ours * 1000:8.1f} ms   baseline {base * 1000:8.1f} ms   {word} {ratio:5.2f}"
        f"  (aim {aim})",
        flush=True,
    )


def main() -> None:
    import compileall

    from lighthouse import __version__

    # As an installed package would be: compiled once, not on every start (an editable install
    # under PYTHONDONTWRITEBYTECODE compiles every module anew each time, about 50 ms here).
    compileall.compile_dir(str(ROOT / "lighthouse"), quiet=1)

    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp)
        results = {"version": __version__, "machine": machine()}
        print(
            f"machine: {results['machine']['renderer']} via {results['machine']['backend']}, "
            f"{results['machine']['cpu_count']} cores",
            flush=True,
        )
        results["cold_start"] = c = cold_start(9, out)
        report("cold start", c["lighthouse_s"], c["minimal_s"], c["ratio"], "ratio", "<= 1.5")
        results["frame"] = f = frame_time(40)
        report("frame time", f["lighthouse_s"], f["minimal_s"], f["ratio"], "ratio", "<= 1.3")
        results["batch"] = b = batch(50, out)
        report("50 scenes", b["one_process_s"], b["separate_processes_s"], b["speedup"], "speedup", ">= 5")
        results["throughput"] = t = throughput(out, jobs=(2,))
        report("100 scenes", t["lighthouse_s"], t["minimal_s"], t["ratio"], "ratio", "<= 0.8")
        print(f"{'':12s} PNG bytes {t['bytes_ratio']:.2f}x the baseline's (aim <= 1.6)", flush=True)
        report("  --jobs 2", t["jobs_2_s"], t["minimal_s"], t["jobs_2_ratio"], "ratio", "<= 0.8")
        results["png_levels"] = levels = png_levels(out)
        print(
            "png levels: "
            + ", ".join(f"{k} {v['ms']:.1f} ms {v['bytes'] / 1000:.0f} kB" for k, v in levels.items()),
            flush=True,
        )
    save_results("core.json", results)


def save_results(name: str, results: dict) -> None:
    """``results`` as bench/results/NAME (JSON), said on stdout."""
    dest = ROOT / "bench" / "results"
    dest.mkdir(exist_ok=True)
    (dest / name).write_text(json.dumps(results, indent=2) + "\n")
    print(f"wrote {dest / name}")


if __name__ == "__main__":
    main()
