"""Bench output: bench.csv and bench.json (one row per configuration, with the machine) and
bench.png: error against time with the Pareto front, and error against triangle count."""

from __future__ import annotations

import csv
import json
import os
import platform
from pathlib import Path

from lighthouse.output.atomic import atomic_path

MARKERS = {"face": "s", "vertex": "^", "fragment": "o"}
FLOOR = 1e-3  # errors below this (in 8-bit steps) are drawn at it on the log axis


def machine(gpu_info: dict) -> dict:
    from lighthouse import __version__

    return {
        "lighthouse": __version__,
        "python": platform.python_version(),
        "platform": platform.platform(),
        "cpu_count": os.cpu_count(),
        "backend": gpu_info.get("backend"),
        "renderer": gpu_info.get("GL_RENDERER"),
        "gl_version": gpu_info.get("GL_VERSION"),
    }


def pareto(rows: list[dict], x: str = "draw_ms", y: str = "rmse_steps") -> list[dict]:
    """Rows no other row beats in both cost and error, fastest first."""
    pts = sorted((r for r in rows if r.get(y) is not None), key=lambda r: (r[x], r[y]))
    front, best = [], float("inf")
    for r in pts:
        if r[y] < best:
            front.append(r)
            best = r[y]
    return front


def write_tables(rows: list[dict], extras: dict, meta: dict, out: Path) -> list[Path]:
    out.mkdir(parents=True, exist_ok=True)
    paths = [out / "bench.csv", out / "bench.json"]
    keys = list(dict.fromkeys(k for r in rows for k in r))
    # Written like every other output (lighthouse/output/atomic.py): whole files, the umask's mode.
    with atomic_path(paths[0]) as tmp, open(tmp, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=[*keys, *meta])
        w.writeheader()
        for r in rows:
            w.writerow({**r, **meta})
    with atomic_path(paths[1]) as tmp:
        tmp.write_text(json.dumps({"machine": meta, "rows": rows, "extras": extras}, indent=1) + "\n")
    return paths


# What each chartable error is called on its axis (bench.png plots RMSE; bench_flip.png FLIP, where
# the rows have it: bench --flip).
METRICS = {
    "rmse_steps": "RMSE against the exact reference (8-bit steps)",
    "flip": "FLIP against the exact reference (0 identical, 1 most different)",
}


def chart(rows: list[dict], meta: dict, path: Path, y: str = "rmse_steps") -> Path:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from lighthouse.scene.lights import DEFAULT

    # One size and light type per chart, so that points differ only in method (all rows are in the CSV).
    size = max(r["size"] for r in rows)
    light = DEFAULT.name if any(r.get("light") == DEFAULT.name for r in rows) else rows[0].get("light")
    rows = [r for r in rows if r["size"] == size and r.get("light") == light]
    models = list(dict.fromkeys(r["model"] for r in rows))
    colours = {m: plt.get_cmap("tab10")(i % 10) for i, m in enumerate(models)}
    fig, (ax, bx) = plt.subplots(1, 2, figsize=(15, 6.5))
    for r in rows:
        if r.get(y) is None:
            continue
        value = max(r[y], FLOOR)
        style = dict(
            marker=MARKERS.get(r["precision"], "o"), color=colours[r["model"]], s=18, alpha=0.7, lw=0
        )
        ax.scatter(r["draw_ms"], value, **style)
        bx.scatter(r["triangles"], value, **style)
    front = pareto(rows, y=y)
    if front:
        ax.plot(
            [r["draw_ms"] for r in front],
            [max(r[y], FLOOR) for r in front],
            "k-",
            lw=1,
            drawstyle="steps-post",
            label="Pareto front",
        )
        for r in front:
            ax.annotate(
                f"{r['model']}/{r['precision']}/d{r['detail']}",
                (r["draw_ms"], max(r[y], FLOOR)),
                fontsize=7,
                xytext=(4, 3),
                textcoords="offset points",
            )
    for a in (ax, bx):
        a.set_xscale("log")
        a.set_yscale("log")
        if y == "rmse_steps":
            a.axhline(1.0, color="grey", lw=0.8, ls="--")
        a.set_ylabel(METRICS[y])
        a.grid(True, which="both", alpha=0.2)
    ax.set_xlabel("frame cost: the passes, synced (ms, median)")
    bx.set_xlabel("triangles")
    ax.set_title(f"error against time ({size}x{size}, {light} light; icosphere detail d)")
    bx.set_title("error against tessellation")
    handles = [plt.Line2D([], [], color=colours[m], marker="o", lw=0, label=m) for m in models]
    handles += [plt.Line2D([], [], color="k", marker=mk, lw=0, label=p) for p, mk in MARKERS.items()]
    handles += [plt.Line2D([], [], color="k", lw=1, label="Pareto front")]
    if y == "rmse_steps":
        handles += [plt.Line2D([], [], color="grey", ls="--", lw=0.8, label="one 8-bit step")]
    bx.legend(handles=handles, fontsize=8, loc="upper right")
    fig.suptitle(
        f"lighthouse bench: {meta.get('renderer')} via {meta.get('backend')}, {meta.get('cpu_count')} cores",
        fontsize=11,
    )
    fig.tight_layout()
    with atomic_path(path) as tmp:
        fig.savefig(tmp, dpi=110, format="png")
    plt.close(fig)
    return path
