"""``make bench``: the area-light specular methods, error against cost, and where each fails.

Measures on this machine (the figures go to docs/area-lights.md): for each model (phong,
blinn-phong, physical) and each case of bench/scenes/area_lights.py (a rect light near a floor; a
large light close to it; high shininess; a grazing view) each method's RMSE in 8-bit steps against
the brute-force specular (a 192 x 192 grid of cells over the light, at 64x64 pixels), and each
method's frame time at 512x512 on the near case, charted as a ratio to the same floor under one
unshadowed point light. Writes bench/results/area_lights.json and docs/images/chart_area.png.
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

    models = list(result["errors"])
    fig, axes = plt.subplots(1, len(models), figsize=(15, 5.4), sharey=True)
    ms = result["ms"]
    for ax, model in zip(axes, models, strict=True):
        base = ms[f"{model} point light"]
        for (case, errs), marker in zip(result["errors"][model].items(), "osD^", strict=False):
            sampled = [m for m in errs if m.startswith("sampled")]
            x = {m: ms[f"{model} {m}"] / base for m in errs}
            color = None
            if sampled:
                (line,) = ax.plot([x[m] for m in sampled], [errs[m] for m in sampled], marker + "-",
                                  label=f"{case}: sampled")  # fmt: skip
                color = line.get_color()
                for m in sampled:
                    ax.annotate(m.split("-")[1], (x[m], errs[m]), fontsize=7, xytext=(3, 3),
                                textcoords="offset points")  # fmt: skip
            rep = "representative" if model != "physical" else "direction (default)"
            (pt,) = ax.plot(x["representative"], errs["representative"], "*", ms=13, color=color,
                            label=f"{case}: {rep}")  # fmt: skip
            ax.plot(x["ltc"], errs["ltc"], "X", ms=11, color=pt.get_color(), label=f"{case}: ltc")
        ax.axhline(1.0, color="grey", ls=":", label="one 8-bit step")
        ax.set_yscale("log")
        ax.set_title(model)
        ax.set_xlabel("frame time / one point light's (near case)")
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=6, loc="best")
    axes[0].set_ylabel("specular RMSE against brute-force quadrature, 8-bit steps")
    size = f"{result['size']}x{result['size']}"
    fig.suptitle(f"area-light specular: error against cost ({size}, one rect light, llvmpipe 2 cores)")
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
    errors: dict[str, dict] = {}
    for model in al.MODELS:
        errors[model] = {}
        for case in al.CASES:
            expected, mask = al.exact(case, model=model)
            errors[model][case] = {
                m: al.error_steps(session, case, m, expected, mask, model=model)
                for m in al.MODEL_METHODS[model]
            }
            print(model, case, {m: round(e, 3) for m, e in errors[model][case].items()}, file=sys.stderr)
    result = {"size": 512, "ms": al.costs(session, 512), "errors": errors}
    print("ms", {k: round(v, 1) for k, v in result["ms"].items()}, file=sys.stderr)
    out = ROOT / "bench" / "results"
    out.mkdir(parents=True, exist_ok=True)
    (out / "area_lights.json").write_text(json.dumps(result, indent=2))
    chart(result, CHART)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
