"""``make bench``: a batch on a Dask cluster (``render --dask``) against ``--jobs`` on this machine.

A real local cluster (bench/local_cluster.py: ``dask scheduler`` and two ``dask worker --nthreads 1``
processes) renders the throughput batch of bench/run.py (100 scenes, 512x512, PNG); the same batch
with --jobs 1 and --jobs 2, interleaved round by round. Then the scheduling overhead per scene: a
task that does nothing, through the same bounded window of futures the render uses. Writes
bench/results/dask.json; the README's deployment sizing reads its figures.
"""

from __future__ import annotations

import statistics
import sys
import tempfile
import time
from collections import deque
from pathlib import Path

from local_cluster import LocalCluster
from run import BATCH_SCENE, LIGHTHOUSE, machine, save_results, timed

COUNT, ROUNDS, NOOPS = 100, 3, 2000


def _noop(name, task, cwd):
    return task[0]


def overhead_per_task(client, count: int) -> float:
    """Seconds a task of the bounded window costs beyond its work (client, scheduler, worker)."""
    window = max(4, 2 * len(client.scheduler_info(n_workers=-1)["workers"]))
    pending: deque = deque()
    start = time.perf_counter()
    for index in range(count):
        pending.append(client.submit(_noop, "", (index,), "", pure=False))
        if len(pending) >= window:
            pending.popleft().result()
    for future in pending:
        future.result()
    return (time.perf_counter() - start) / count


def png_ms(path: Path) -> float:
    """Milliseconds to compress one of the batch's images at render.png_compression's default (1)."""
    import numpy as np
    from PIL import Image

    pixels = np.asarray(Image.open(path))
    times = []
    for _ in range(5):
        t = time.perf_counter()
        Image.fromarray(pixels).save(path.with_suffix(".again.png"), compress_level=1)
        times.append(time.perf_counter() - t)
    return 1000 * min(times)


def main() -> None:
    results: dict = {"machine": machine(), "scenes": COUNT}
    with tempfile.TemporaryDirectory() as tmp, LocalCluster(Path(tmp)) as cluster:
        out = Path(tmp)
        paths = []
        for i in range(COUNT):
            p = out / f"s{i:03d}.yaml"
            p.write_text(BATCH_SCENE.format(g=0.2 + 0.6 * i / COUNT, extra=""))
            paths.append(str(p))
        render = [*LIGHTHOUSE, "render", *paths]
        results["dask_first_s"] = timed([*render, "-o", str(out / "first") + "/", "--dask", cluster.address])
        runs: dict[str, list[float]] = {"jobs_1": [], "jobs_2": [], "dask_2_workers": []}
        for _ in range(ROUNDS):  # interleaved: drift on the shared machine hits every side alike
            runs["jobs_1"].append(timed([*render, "-o", str(out / "j1") + "/", "--jobs", "1"]))
            runs["jobs_2"].append(timed([*render, "-o", str(out / "j2") + "/", "--jobs", "2"]))
            runs["dask_2_workers"].append(
                timed([*render, "-o", str(out / "d") + "/", "--dask", cluster.address])
            )
        for name, times in runs.items():
            results[f"{name}_s"] = statistics.median(times)
        results["dask_vs_jobs_2"] = results["dask_2_workers_s"] / results["jobs_2_s"]
        pngs = sorted((out / "d").glob("*.png"))
        results["png_bytes_per_scene"] = sum(f.stat().st_size for f in pngs) / len(pngs)
        results["png_ms_per_scene"] = png_ms(pngs[0])
        with cluster.client() as client:
            overhead_per_task(client, 100)  # warm
            results["overhead_per_scene_ms"] = 1000 * overhead_per_task(client, NOOPS)
    results["scenes_per_s_per_worker"] = COUNT / results["dask_2_workers_s"] / 2
    # A million renders a day, from these figures (the README's sizing).
    results["million_a_day_workers"] = 1e6 / 86400 / results["scenes_per_s_per_worker"]
    results["million_a_day_gb"] = 1e6 * results["png_bytes_per_scene"] / 1e9
    print(
        f"dask: {COUNT} scenes in {results['dask_2_workers_s']:.2f} s on 2 workers (first batch, cold: "
        f"{results['dask_first_s']:.2f} s); --jobs 2 {results['jobs_2_s']:.2f} s, --jobs 1 "
        f"{results['jobs_1_s']:.2f} s; ratio to --jobs 2 {results['dask_vs_jobs_2']:.2f}; scheduling "
        f"{results['overhead_per_scene_ms']:.2f} ms a scene",
        flush=True,
    )
    save_results("dask.json", results)


if __name__ == "__main__":
    sys.exit(main())
