"""``make bench``: screen space against forward shading, and the geometry buffer's layouts.

Measures on this machine (the figures go to the README's "Screen space" section):
  light counts  frame time of forward (eye space) and screen space, 1 to 4096 point lights of range
                0.6 over a floor and 25 spheres at 512x512, the crossing point, and the aim: screen
                space at least 3x faster at 1024 lights, the images within 2/255;
  layouts       each geometry-buffer layout's bytes a pixel, frame time and error (largest
                difference from eye space, RMSE against the exact reference);
  tiles         the light tiles' side at 1024 lights.
Writes bench/results/screen_space.json, docs/images/chart_lights.png and chart_gbuffer.png.
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent


def chart_lights(result: dict, path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(8, 5))
    n = result["counts"]
    ax.loglog(n, result["forward_ms"], "o-", label="forward (eye space): every light at every fragment")
    ax.loglog(n, result["screen_ms"], "s-", label="screen space: the lights listed for the pixel's tile")
    if result["crossing"]:
        ax.axvline(
            result["crossing"], color="grey", ls=":", label=f"crossing at {result['crossing']:.0f} lights"
        )
    ax.set_xlabel("point lights (range 0.6)")
    ax.set_ylabel("frame time, ms (synced draw)")
    ax.set_title(f"frame time against light count ({result['size']}x{result['size']}, floor and 25 spheres)")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend()
    fig.tight_layout()
    fig.savefig(path, dpi=90)
    plt.close(fig)


def chart_layouts(result: dict, path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, (ax, bx) = plt.subplots(1, 2, figsize=(12, 4.8))
    for name, r in result["layouts"].items():
        worst = max(r["max_steps_vs_eye"], r["max_steps_lights"])
        ax.scatter(r["draw_ms"], worst, s=40 + 4 * r["bytes_per_pixel"])
        ax.annotate(f"{name} ({r['bytes_per_pixel']} B)", (r["draw_ms"], worst), fontsize=8)
        bx.scatter(r["draw_ms_lights"], r["rmse_steps"], s=40 + 4 * r["bytes_per_pixel"])
        bx.annotate(name, (r["draw_ms_lights"], r["rmse_steps"]), fontsize=8)
    ax.axhline(1.0, color="grey", ls=":", label="one 8-bit step")
    ax.set_xlabel("frame time, ms (a sphere, 3 lights)")
    ax.set_ylabel("largest difference from eye space, 8-bit steps (both scenes)")
    ax.set_yscale("symlog", linthresh=0.1)
    ax.set_ylim(0, 100)
    ax.legend()
    bx.set_xlabel(f"frame time, ms (floor and 25 spheres, {result['lights']} lights)")
    bx.set_ylabel("RMSE against the exact reference, steps")
    fig.suptitle(f"geometry-buffer layouts at {result['size']}x{result['size']} (marker area: bytes a pixel)")
    fig.tight_layout()
    fig.savefig(path, dpi=90)
    plt.close(fig)


def main() -> int:
    from bench.scenes import screen_space
    from lighthouse.frame import Renderer

    quick = "--quick" in sys.argv
    with Renderer() as session:
        counts = (1, 16, 256) if quick else (1, 4, 16, 64, 256, 1024, 4096)
        lights = screen_space.light_counts(session, counts, 256 if quick else 512, 1 if quick else 3)
        for n, f, s, d in zip(
            counts, lights["forward_ms"], lights["screen_ms"], lights["max_steps"], strict=True
        ):
            print(f"lights {n:5d}: forward {f:9.1f} ms  screen {s:8.1f} ms  {f / s:6.2f}x  max {d:.2f} steps")
        crossing = lights["crossing"]
        print(f"crossing: {'none' if crossing is None else f'{crossing:.0f} lights'}", flush=True)
        layouts = screen_space.layouts(session, 256 if quick else 512, 3 if quick else 9)
        for name, r in layouts["layouts"].items():
            print(
                f"layout {name:14s} {r['bytes_per_pixel']:3d} B/px  {r['draw_ms']:7.1f} ms  "
                f"{r['draw_ms_lights']:7.1f} ms ({layouts['lights']} lights)  "
                f"max {r['max_steps_vs_eye']:.2f} / {r['max_steps_lights']:.2f} steps vs eye  "
                f"RMSE {r['rmse_steps']:.3f}",
                flush=True,
            )
        tiles = screen_space.tile_sizes(session, count=256 if quick else 1024, size=256 if quick else 512)
        print("tiles: " + ", ".join(f"{k} px {v:.1f} ms" for k, v in tiles["draw_ms"].items()))
    result = {"lights": lights, "layouts": layouts, "tiles": tiles}
    if 1024 in counts:
        k = counts.index(1024)
        aim = lights["forward_ms"][k] / lights["screen_ms"][k]
        result["aim"] = {"speedup_at_1024": aim, "max_steps_at_1024": lights["max_steps"][k]}
        print(
            f"aim: screen space {aim:.1f}x faster than forward at 1024 lights (aim >= 3), "
            f"images within {lights['max_steps'][k]:.2f} steps (aim <= 2)"
        )
    if not quick:
        out = ROOT / "bench" / "results"
        out.mkdir(parents=True, exist_ok=True)
        (out / "screen_space.json").write_text(json.dumps(result, indent=2) + "\n")
        chart_lights(lights, ROOT / "docs" / "images" / "chart_lights.png")
        chart_layouts(layouts, ROOT / "docs" / "images" / "chart_gbuffer.png")
    return 0


if __name__ == "__main__":
    sys.exit(main())
