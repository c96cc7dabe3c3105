"""``make bench``: peak memory (RSS) of a run bounded by configuration, not by the batch (issue #12).

Each case runs lighthouse in a fresh process and reports that process's peak RSS:
  sheet        a 256-cell comparison of 256x256 cells (aim: under 400 MB);
  varied       40 scenes of 40 sizes and tessellations in one render call (aim: under 400 MB);
  long         1000 scenes against 10 of the same (aim: no more);
  8192         one 8192x8192 render (within the stated 4 GiB budget), and 16384x16384 refused
               before anything is allocated (exit 2, naming the memory it would need).
Writes bench/results/memory.json.
"""

from __future__ import annotations

import json
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
PROBE = (
    "import resource, sys\n"
    "from lighthouse.cli import main\n"
    "try:\n    main(sys.argv[1:])\nexcept SystemExit as e:\n    code = e.code\nelse:\n    code = 0\n"
    "print('RSS', resource.getrusage(resource.RUSAGE_SELF).ru_maxrss * 1024, code, file=sys.stderr)\n"
)


def peak(args: list[str]) -> tuple[int, int, str]:
    """(peak RSS in bytes, exit status, stderr's last other line) of ``lighthouse ARGS``."""
    out = subprocess.run([sys.executable, "-c", PROBE, *args], capture_output=True, text=True, cwd=ROOT)
    lines = out.stderr.strip().splitlines()
    rss, code = (int(x) for x in lines[-1].split()[1:3])
    return rss, code, lines[-2] if len(lines) > 1 else ""


def scene(path: Path, size: int, detail: int, mesh: str = "icosphere") -> str:
    path.write_text(f"objects: [{{mesh: {mesh}, detail: {detail}}}]\nrender: {{size: [{size}, {size}]}}\n")
    return str(path)


def main() -> int:
    mb = lambda b: round(b / 1e6)  # noqa: E731
    results = {}
    with tempfile.TemporaryDirectory() as tmp:
        t = Path(tmp)
        ks = ",".join(str(round(0.05 + 0.06 * i, 2)) for i in range(16))
        shininess = ",".join(str(4 + 4 * i) for i in range(16))
        rss, code, _ = peak(
            [
                "compare",
                "scenes/reference_sphere.yaml",
                "--vary",
                f"objects[0].material.ks={ks}",
                "--vary",
                f"objects[0].material.shininess={shininess}",
                "--size",
                "256x256",
                "-o",
                str(t / "sheet.png"),
            ]
        )
        results["sheet_256_cells_mb"] = mb(rss)
        print(f"sheet of 256 cells of 256x256: {mb(rss)} MB (aim < 400), exit {code}", flush=True)
        varied = [scene(t / f"v{i:02d}.yaml", 256 + 24 * i, 1 + i % 6) for i in range(40)]
        rss, code, _ = peak(["render", *varied, "-o", str(t / "varied") + "/", "--jobs", "1"])
        results["varied_40_mb"] = mb(rss)
        print(f"40 scenes of 40 sizes and details: {mb(rss)} MB (aim < 400), exit {code}", flush=True)
        same = [scene(t / f"s{i:04d}.yaml", 512, 3) for i in range(1000)]
        ten, _, _ = peak(["render", *same[:10], "-o", str(t / "ten") + "/", "--jobs", "1"])
        thousand, code, _ = peak(["render", *same, "-o", str(t / "thousand") + "/", "--jobs", "1"])
        results.update(ten_scenes_mb=mb(ten), thousand_scenes_mb=mb(thousand))
        print(
            f"1000 scenes: {mb(thousand)} MB, 10 scenes: {mb(ten)} MB (aim: no more), exit {code}", flush=True
        )
        big = scene(t / "big.yaml", 8192, 3)
        rss, code, _ = peak(["render", big, "-o", str(t / "big.png")])
        results["render_8192_mb"] = mb(rss)
        print(f"8192x8192: {mb(rss)} MB (budget 4 GiB), exit {code}", flush=True)
        huge = scene(t / "huge.yaml", 16384, 3)
        rss, code, said = peak(["render", huge, "-o", str(t / "huge.png")])
        results.update(render_16384_mb=mb(rss), render_16384_exit=code, render_16384_error=said)
        print(f"16384x16384: exit {code} at {mb(rss)} MB: {said}", flush=True)
    dest = ROOT / "bench" / "results"
    dest.mkdir(exist_ok=True)
    (dest / "memory.json").write_text(json.dumps(results, indent=2) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
