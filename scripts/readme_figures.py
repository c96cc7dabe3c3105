"""Prints the README's measured tables from bench/results/*.json (written by make bench), so that
the figures in the README are the ones measured, not typed."""

from __future__ import annotations

import json
from pathlib import Path

RESULTS = Path(__file__).resolve().parent.parent / "bench" / "results"


def main() -> None:
    core = json.loads((RESULTS / "core.json").read_text())
    watch = json.loads((RESULTS / "watch.json").read_text())
    bench = json.loads((RESULTS / "bench.json").read_text())
    c, f, b = core["cold_start"], core["frame"], core["batch"]
    print("| measure | lighthouse | minimal | ratio | aim |\n| --- | --- | --- | --- | --- |")
    print(f"| cold start, process start to PNG written (median of {c['runs']}) | {c['lighthouse_s'] * 1000:.0f} ms "
          f"| {c['minimal_s'] * 1000:.0f} ms | {c['ratio']:.2f} | ≤ 1.5 |")
    print(f"| frame time, warm, draw + float readback (median of {f['frames']}, ×3) | {f['lighthouse_s'] * 1000:.1f} ms"
          f" | {f['minimal_s'] * 1000:.1f} ms | {f['ratio']:.2f} | ≤ 1.3 |")
    print(f"| {b['scenes']} scenes (256x256): one process vs {b['scenes']} processes | {b['one_process_s']:.2f} s | "
          f"{b['separate_processes_s']:.2f} s | {b['speedup']:.1f}x faster | ≥ 5x |")
    print(f"\nwatch: shader {watch['shader_median_ms']:.0f} ms, yaml {watch['yaml_median_ms']:.0f} ms\n")
    ex = bench["extras"]
    print("| cel at 512x512 | draw (ms, median) |\n| --- | --- |")
    for k, v in ex["cel"]["draw_ms"].items():
        print(f"| {k} | {v:.2f} |")
    print("\n| outline at 512x512 | draw (ms, median) |\n| --- | --- |")
    for k, v in ex["outlines"]["draw_ms"].items():
        print(f"| {k} | {v:.2f} |")
    print("\n| scene | detail: auto | fixed detail 7 | speed-up | RMSE auto / fixed (steps) | auto vs fixed, RMSE |")
    print("| --- | --- | --- | --- | --- | --- |")
    for name, a in ex.get("auto", {}).items():
        print(f"| {name} | {a['auto_ms']:.1f} ms, {a['auto_triangles']} triangles (details {a['auto_details']}) | "
              f"{a['fixed_ms']:.1f} ms, {a['fixed_triangles']} triangles | {a['speedup']:.0f}x | "
              f"{a['auto_rmse_steps']:.2f} / {a['fixed_rmse_steps']:.3f} | {a['auto_vs_fixed_rmse_steps']:.2f} |")
    rows = bench["rows"]
    print(f"\n{len(rows)} configurations; machine: {bench['machine']}")
    from lighthouse.benchmark.report import pareto

    big = [r for r in rows if r["size"] == max(x["size"] for x in rows) and r["light"] == "point"]
    print("\nPareto front (512, point):", ", ".join(f"{r['model']}/{r['precision']}/d{r['detail']} "
                                                 f"({r['draw_ms']:.2f} ms, {r['rmse_steps']:.3f})" for r in pareto(big)))
    for model in ("blinn-phong", "lambert"):
        for p in ("face", "vertex", "fragment"):
            sel = sorted((r for r in big if r["model"] == model and r["precision"] == p), key=lambda r: r["detail"])
            print(model, p, " ".join(f"d{r['detail']}:{r['rmse_steps']:.2f}/{r['draw_ms']:.1f}ms" for r in sel))


if __name__ == "__main__":
    main()
