"""``make bench``: the area-light specular methods, error against cost, and where each fails.

Measures on this machine (the figures go to the README's "Area lights" section): for each case of
bench/scenes/area_lights.py (a rect light near a floor; a large light close to it; high
shininess; a grazing view) each method's RMSE in 8-bit steps against the brute-force specular
(a 192 x 192 grid of cells over the light, at 64x64 pixels), and each method's frame time at
512x512 on the near case. Writes bench/results/area_lights.json and docs/images/chart_area.png.
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
CHART = ROOT / "docs" / "images" / "chart_area.png"


def chart(result: dict, path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(10.5, 5.2))
    ms = result["ms"]
    for (case, errs), marker in zip(result["errors"].items(), "osD^", strict=False):
        sampled = [m for m in errs if m.startswith("sampled")]
        (line,) = ax.plot(
            [ms[m] for m in sampled], [errs[m] for m in sampled], marker + "-", label=f"{case}: sampled"
        )
        ax.plot(
            ms["representative"],
            errs["representative"],
            "*",
            ms=14,
            color=line.get_color(),
            label=f"{case}: representative",
        )
        for m in sampled:
            ax.annotate(
                m.split("-")[1], (ms[m], errs[m]), fontsize=7, xytext=(3, 3), textcoords="offset points"
            )
    diffuse = ms["diffuse only"]
    ax.axvline(diffuse, color="grey", ls="--", label=f"the exact diffuse alone ({diffuse:.0f} ms)")
    ax.axhline(1.0, color="grey", ls=":", label="one 8-bit step")
    ax.set_yscale("log")
    ax.set_xlabel(
        f"frame time, ms ({result['size']}x{result['size']}, near case, one rect light, llvmpipe 2 cores)"
    )
    ax.set_ylabel("specular RMSE against brute-force quadrature, 8-bit steps")
    ax.set_title("area-light specular: error against cost, per failure case")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.01, 1.0))
    fig.tight_layout()
    fig.savefig(path, dpi=90)
    plt.close(fig)


def main() -> int:
    if "--chart-only" in sys.argv:  # redraw from the last run's figures
        chart(json.loads((ROOT / "bench" / "results" / "area_lights.json").read_text()), CHART)
        return 0
    sys.path.insert(0, str(ROOT))
    from bench.scenes import area_lights as al
    from lighthouse.frame import Renderer

    session = Renderer()
    errors = {}
    for case in al.CASES:
        expected, mask = al.exact(case)
        errors[case] = {m: al.error_steps(session, case, m, expected, mask) for m in al.METHODS}
        print(case, {m: round(e, 3) for m, e in errors[case].items()}, file=sys.stderr)
    result = {"size": 512, "ms": al.costs(session, 512), "errors": errors}
    print("ms", {k: round(v, 1) for k, v in result["ms"].items()}, file=sys.stderr)
    out = ROOT / "bench" / "results"
    out.mkdir(parents=True, exist_ok=True)
    (out / "area_lights.json").write_text(json.dumps(result, indent=2))
    chart(result, CHART)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
