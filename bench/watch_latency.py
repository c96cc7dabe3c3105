"""Hot-reload latency: from saving a file to the new PNG written, for the reference sphere at
512x512, through a real ``lighthouse watch`` process (watchfiles, debounce, compile, render, PNG).

    fragment-shader edit: aim median < 250 ms;  YAML-only edit: aim median < 150 ms.
Writes bench/results/watch.json.
"""

from __future__ import annotations

import json
import shutil
import statistics
import subprocess
import sys
import tempfile
import threading
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
EDITS = 15


def wait_for_change(path: Path, before: int, timeout: float = 10.0) -> float:
    deadline = time.perf_counter() + timeout
    while time.perf_counter() < deadline:
        try:
            if path.stat().st_mtime_ns != before:
                return time.perf_counter()
        except FileNotFoundError:
            pass
        time.sleep(0.001)
    raise RuntimeError(f"{path} did not change within {timeout} s")


def measure(edit, out: Path) -> list[float]:
    times = []
    for i in range(EDITS):
        before = out.stat().st_mtime_ns
        t = time.perf_counter()
        edit(i)
        times.append(wait_for_change(out, before) - t)
        time.sleep(0.3)  # let the watcher settle, so that each edit is its own burst
    return times


def main() -> None:
    with tempfile.TemporaryDirectory() as tmp:
        d = Path(tmp)
        (d / "glsl" / "lib").mkdir(parents=True)
        shader = d / "glsl" / "lib" / "blinn_phong.glsl"
        shutil.copy(ROOT / "glsl" / "lib" / "blinn_phong.glsl", shader)
        scene = d / "s.yaml"
        shutil.copy(ROOT / "scenes" / "reference_sphere.yaml", scene)
        out = d / "out.png"
        proc = subprocess.Popen(
            [sys.executable, "-m", "lighthouse", "watch", "s.yaml", "-o", "out.png", "--glsl", "glsl"],
            cwd=d,
            stdout=subprocess.PIPE,
            stderr=subprocess.PIPE,
            text=True,
        )
        ready = threading.Event()

        def pump(stream):
            for line in stream:
                if line.startswith("watching"):
                    ready.set()

        for s in (proc.stdout, proc.stderr):
            threading.Thread(target=pump, args=(s,), daemon=True).start()
        if not ready.wait(30):
            raise RuntimeError("watch did not start")
        base_shader, base_scene = shader.read_text(), scene.read_text()
        anchor = "r.diffuse += light.radiance * u_kd * s.albedo * NL;"

        def shader_edit(i):
            shader.write_text(
                base_shader.replace(anchor, anchor[:-1] + f" * {1.0 - 0.01 * (i % 2 + 1):.2f};")
            )

        def yaml_edit(i):
            scene.write_text(
                base_scene.replace("color: [0.8, 0.3, 0.2]", f"color: [0.8, 0.3, {0.2 + 0.01 * i:.2f}]")
            )

        glsl = measure(shader_edit, out)
        yaml = measure(yaml_edit, out)
        proc.terminate()
        proc.wait(10)
    result = {"shader_edit_ms": [t * 1000 for t in glsl], "yaml_edit_ms": [t * 1000 for t in yaml]}
    m_glsl, m_yaml = statistics.median(glsl) * 1000, statistics.median(yaml) * 1000
    result.update(shader_median_ms=m_glsl, yaml_median_ms=m_yaml)
    print(
        f"watch latency  shader edit median {m_glsl:6.0f} ms (aim < 250)   yaml edit median {m_yaml:6.0f} ms "
        f"(aim < 150), {EDITS} edits each"
    )
    dest = ROOT / "bench" / "results"
    dest.mkdir(exist_ok=True)
    (dest / "watch.json").write_text(json.dumps(result, indent=2) + "\n")


if __name__ == "__main__":
    main()
