"""``make bench``: shadow maps' cost and accuracy, and where they fail (README "Shadows").

Measures on this machine, a sphere over a floor at 512x512 (bench/scenes/shadows.py):
  cost       the synced frame time of each method (none, pcf 3, pcf 5) at map resolutions 512 to
             4096, for a directional, a spot and a point light, as ratios to the unshadowed frame;
  accuracy   the shadow's IoU against the exact one and its edge error in pixels, by resolution;
  acne       exactly lit pixels too dark against the slope bias, on a floor lit at 66 degrees;
  peter-pan  the gap between a wall's contact line and its shadow against the constant bias.
Writes bench/results/shadows.json and docs/images/chart_shadows.png. ``--quick``: fewer rounds.
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
RESOLUTIONS = (512, 1024, 2048, 4096)
METHODS = {"none": ("none", 1), "pcf 3": ("pcf", 3), "pcf 5": ("pcf", 5)}
GRAZING = "{{type: directional, direction: [-1, -0.45, -0.3], shadow: {shadow}}}"


def chart(result: dict, path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(2, 2, figsize=(11, 8))
    ax = axes[0, 0]
    for light, rows in result["cost"].items():
        for method, ratios in rows.items():
            ax.plot(
                RESOLUTIONS, ratios, "o-" if light == "directional" else ".--", label=f"{light}, {method}"
            )
    ax.set_xscale("log", base=2)
    ax.set_xlabel("map resolution (texels a side; a point light: each face)")
    ax.set_ylabel("frame time / unshadowed frame")
    ax.set_title("cost (512x512, llvmpipe, 2 cores)")
    ax.legend(fontsize=6, ncol=2)
    ax.grid(True, alpha=0.3)
    bx = axes[0, 1]
    for method, rows in result["accuracy"].items():
        bx.plot(RESOLUTIONS, [r["edge_px"] for r in rows], "o-", label=f"{method}: edge error")
    bx.set_xscale("log", base=2)
    bx.set_yscale("log")
    bx.set_xlabel("map resolution")
    bx.set_ylabel("shadow edge error, pixels (vs the exact ray-cast)")
    bx.set_title("aliasing: the edge follows the texels (directional)")
    bx.grid(True, which="both", alpha=0.3)
    bx.legend(fontsize=8)
    cx = axes[1, 0]
    for method, rows in result["acne"].items():
        cx.plot(result["slopes"], [100 * a for a in rows], "o-", label=method)
    cx.axhline(0.5, color="grey", ls=":", label="the aim: 0.5%")
    cx.set_yscale("symlog", linthresh=0.01)
    cx.set_ylim(0, 150)
    cx.set_xlabel("shadow.slope_bias (texels x tan; bias 0.5, normal offset 1)")
    cx.set_ylabel("acne: lit floor pixels darkened, %")
    cx.set_title("acne against the slope bias (light 66 degrees from the normal)")
    cx.grid(True, alpha=0.3)
    cx.legend(fontsize=8)
    dx = axes[1, 1]
    for res, gaps in result["peter_pan"].items():
        dx.plot(result["biases"], gaps, "o-", label=f"resolution {res}")
    dx.set_xscale("log", base=2)
    dx.set_xlabel("shadow.bias (texels)")
    dx.set_ylabel("gap at the contact line, pixels")
    dx.set_title("peter-panning against the bias (a wall on the floor)")
    dx.grid(True, alpha=0.3)
    dx.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=90)
    plt.close(fig)


def main() -> int:
    from bench.scenes import shadows as sh
    from lighthouse.frame import Renderer

    quick = "--quick" in sys.argv
    rounds = 3 if quick else 7
    result: dict = {"size": 512, "resolutions": list(RESOLUTIONS), "machine": "2 cores, llvmpipe"}
    with Renderer() as session:
        result["cost"] = {}
        for light in ("directional", "spot", "point"):
            texts = {"off": sh.scene_text(light, shadow="false")}
            for method, (f, k) in METHODS.items():
                for res in RESOLUTIONS:
                    if light == "point" and res > 2048:
                        continue  # six 4096^2 faces: 400 MiB, over the atlas's limit
                    texts[f"{method} {res}"] = sh.scene_text(
                        light, shadow=sh.shadow_setting(filter=f, kernel=k, resolution=res)
                    )
            ms = sh.timed(session, texts, rounds)
            rows = {
                m: [ms[f"{m} {r}"] / ms["off"] if f"{m} {r}" in ms else float("nan") for r in RESOLUTIONS]
                for m in METHODS
            }
            result["cost"][light] = rows
            result.setdefault("off_ms", {})[light] = ms["off"]
            print(
                f"cost {light}: unshadowed {ms['off']:.1f} ms; "
                + "; ".join(f"{m} " + " ".join(f"{x:.2f}" for x in v) for m, v in rows.items()),
                flush=True,
            )
        result["accuracy"] = {}
        for method, (f, k) in METHODS.items():
            rows = []
            for res in RESOLUTIONS:
                m = sh.measure(
                    session, sh.scene_text(shadow=sh.shadow_setting(filter=f, kernel=k, resolution=res))
                )
                rows.append({"iou": m.iou, "edge_px": m.edge_px, "acne": m.acne})
            result["accuracy"][method] = rows
            print(
                f"accuracy {method}: "
                + ", ".join(
                    f"{r}: IoU {x['iou']:.3f} edge {x['edge_px']:.2f} px"
                    for r, x in zip(RESOLUTIONS, rows, strict=True)
                ),
                flush=True,
            )
        result["slopes"] = [0.0, 0.25, 0.5, 1.0, 2.0, 4.0]
        result["acne"] = {
            method: [
                sh.measure(
                    session,
                    sh.scene_text(
                        GRAZING.format(shadow=sh.shadow_setting(filter=f, kernel=k, slope_bias=s)), size=384
                    ),
                ).acne
                for s in result["slopes"]
            ]
            for method, (f, k) in METHODS.items()
        }
        print("acne by slope bias: " + str(result["acne"]), flush=True)
        result["biases"] = [0.5, 2.0, 8.0, 32.0]
        result["peter_pan"] = {
            res: [
                sh.contact_gap(sh.measure(session, sh.wall_text(sh.shadow_setting(resolution=res, bias=b))))
                for b in result["biases"]
            ]
            for res in (512, 2048)
        }
        print("peter-panning gap (px) by bias: " + str(result["peter_pan"]), flush=True)
    out = ROOT / "bench/results"
    out.mkdir(parents=True, exist_ok=True)
    (out / "shadows.json").write_text(json.dumps(result, indent=2))
    chart(result, ROOT / "docs/images/chart_shadows.png")
    print(f"wrote {out / 'shadows.json'} and docs/images/chart_shadows.png")
    return 0


if __name__ == "__main__":
    sys.exit(main())
