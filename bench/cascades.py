"""``make bench``: cascaded shadow maps (shadow.cascades) against one map, accuracy against cost.

Measures on this machine, the cascades' scene (bench/scenes/cascades.py: a 200-unit floor seen to
the horizon, spheres at 5, 13 and 30 units, 512x512): for one map at 1024 to 4096 and for 2 to 4
cascades, the shadowed floor's IoU against the reference's shadow rays, each sphere's shadow's,
the acne among exactly lit pixels and the frame time over the unshadowed frame's (interleaved).
Writes bench/results/cascades.json and docs/images/chart_cascades.png (docs/shadows.md).
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
CHART = ROOT / "docs" / "images" / "chart_cascades.png"
SETTINGS = {  # label: shadow setting
    "one map, 1024": "{cascades: 1, resolution: 1024}",
    "one map, 2048": "{cascades: 1}",
    "one map, 4096": "{cascades: 1, resolution: 4096}",
    "2 cascades": "{cascades: 2}",
    "auto (3 cascades)": "true",
    "4 cascades": "{cascades: 4}",
    "3 cascades, split 0.5": "{cascades: 3, cascade_split: 0.5}",
    "3 cascades of 2048": "{cascades: 3, resolution: 2048}",
}


def chart(result: dict, path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(9, 5.2))
    for label, r in result["settings"].items():
        one = label.startswith("one map")
        (p,) = ax.plot(r["time_ratio"], r["iou"], "s" if one else "o", ms=8, label=label)
        ax.plot([r["time_ratio"]] * len(r["spheres"]), r["spheres"], "_", ms=12, color=p.get_color())
    ax.axhline(0.95, color="grey", ls=":", label="the issue's bar: 0.95 overall")
    ax.axhline(0.9, color="grey", ls="--", label="and 0.9 each sphere's (the dashes)")
    ax.set_xlabel("frame time / the unshadowed frame's (512x512, llvmpipe, 2 cores)")
    ax.set_ylabel("IoU of the shadowed floor against the exact shadow")
    ax.set_title("cascaded shadow maps on a 200-unit floor: accuracy against cost")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=7, loc="lower right")
    fig.tight_layout()
    fig.savefig(path, dpi=90)
    plt.close(fig)


def main() -> int:
    if "--chart-only" in sys.argv:
        chart(json.loads((ROOT / "bench" / "results" / "cascades.json").read_text()), CHART)
        return 0
    sys.path.insert(0, str(ROOT))
    from bench.scenes.cascades import FLOOR_INDEX, each_shadow, floor
    from bench.scenes.shadows import measure, timed, unshadowed_text
    from lighthouse.frame import Renderer

    session = Renderer()
    session.render = lambda sc: session.draw(sc).image
    texts = {label: floor(setting) for label, setting in SETTINGS.items()}
    ms = timed(session, {**texts, "unshadowed": unshadowed_text(floor())}, rounds=5)
    settings = {}
    for label, text in texts.items():
        m = measure(session, text, floor_index=FLOOR_INDEX)
        settings[label] = {
            "iou": m.iou,
            "spheres": each_shadow(m),
            "acne": m.acne,
            "time_ratio": ms[label] / ms["unshadowed"],
        }
        print(label, {k: v if isinstance(v, list) else round(v, 4) for k, v in settings[label].items()})
    result = {"unshadowed_ms": ms["unshadowed"], "settings": settings}
    out = ROOT / "bench" / "results"
    out.mkdir(parents=True, exist_ok=True)
    (out / "cascades.json").write_text(json.dumps(result, indent=2))
    chart(result, CHART)
    print(f"wrote {CHART}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
