"""``render --dask``: a batch on a real Dask cluster (a scheduler and two workers started with
Dask's own command line, bench/local_cluster.py) writes exactly what a local render writes, says
what it says, and loses nothing when a worker dies mid-batch."""

from __future__ import annotations

import os
import subprocess
import sys
import time
from pathlib import Path

import pytest

from bench.local_cluster import LocalCluster

ROOT = Path(__file__).parents[2]
# A mesh file, a texture, a ramp file, a hierarchy, post-process outlines: every kind of input a
# worker must find through the client's folder.
SCENES = [
    f"scenes/{n}.yaml"
    for n in ("albedo", "gooch_teapot", "toon_sphere", "world", "outline_canny", "truck", "minimal")
]


def run(*args: str, env: dict | None = None, cwd: Path = ROOT) -> subprocess.CompletedProcess:
    return subprocess.run(
        [sys.executable, "-m", "lighthouse", *args],
        capture_output=True,
        text=True,
        cwd=cwd,
        timeout=300,
        env={**os.environ, **(env or {})},
    )


@pytest.fixture(scope="module")
def cluster(tmp_path_factory):
    with LocalCluster(tmp_path_factory.mktemp("dask")) as c:
        yield c


def written(folder: Path) -> dict[str, bytes]:
    return {p.name: p.read_bytes() for p in sorted(folder.iterdir())}


def test_a_batch_on_the_cluster_writes_and_prints_what_a_local_render_does(cluster, tmp_path):
    local = run("render", *SCENES, "-o", str(tmp_path / "local"), "--jobs", "1", "--size", "96x64")
    remote = run(
        "render", *SCENES, "-o", str(tmp_path / "dask"), "--dask", cluster.address, "--size", "96x64"
    )
    assert remote.returncode == local.returncode == 0, remote.stderr
    assert written(tmp_path / "dask") == written(tmp_path / "local")  # byte for byte
    assert remote.stdout.replace(str(tmp_path / "dask"), "OUT") == local.stdout.replace(
        str(tmp_path / "local"), "OUT"
    )
    assert len(remote.stdout.split()) == len(SCENES)


def test_relative_paths_and_failures_as_a_local_batch_reports_them(cluster, tmp_path):
    (tmp_path / "bad.yaml").write_text("objects: [{mesh: sphere}]\nshading: {model: phongg}\n")
    (tmp_path / "broken.yaml").write_text("objects: [{mesh: missing.obj}]\n")
    (tmp_path / "good.yaml").write_text((ROOT / "scenes" / "minimal.yaml").read_text())
    args = ("render", "bad.yaml", "good.yaml", "broken.yaml", "-o", "out/", "--size", "32x32")
    local = run(*args, "--jobs", "1", cwd=tmp_path)
    (tmp_path / "out" / "good.png").rename(tmp_path / "local.png")
    # The address from the environment, as a job script would set it; the workers run in another
    # folder, so the relative paths reach them only as the client's folder.
    remote = run(*args, env={"LIGHTHOUSE_DASK": str(cluster.scheduler_file)}, cwd=tmp_path)
    assert remote.returncode == local.returncode == 2  # bad input among the failures
    assert remote.stdout == local.stdout == "out/good.png\n"
    errors = [line for line in remote.stderr.splitlines() if line.startswith("error: ")]
    assert errors == [line for line in local.stderr.splitlines() if line.startswith("error: ")]
    assert len(errors) == 2 and "bad.yaml:2:18: shading.model" in errors[0] and "missing.obj" in errors[1]
    assert (tmp_path / "out" / "good.png").read_bytes() == (tmp_path / "local.png").read_bytes()


def test_a_worker_holds_the_clients_read_policy(cluster, tmp_path):
    """A scene naming a file outside its folder and the client's working directory is refused on
    the worker as locally, its contents never printed; the client's --allow-read travels with
    the tasks (for those scenes alone: the next batch without it is refused again)."""
    secret = tmp_path / "secret"
    secret.mkdir()
    token = "TOKEN-not-to-be-printed"
    (secret / "s.obj").write_text(f"# {token}\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n")
    work = tmp_path / "work"
    work.mkdir()
    (work / "thief.yaml").write_text("objects: [{mesh: ../secret/s.obj}]\n")
    args = ("render", "thief.yaml", "-o", "out/", "--size", "32x32", "--dask", cluster.address)
    refused = run(*args, cwd=work)
    assert refused.returncode == 2, refused.stderr
    assert "is outside the folders this scene may read" in refused.stderr and token not in refused.stderr
    allowed = run(*args, "--allow-read", str(secret), cwd=work)
    assert allowed.returncode == 0 and (work / "out" / "thief.png").is_file(), allowed.stderr
    (work / "out" / "thief.png").unlink()
    again = run(*args, cwd=work)
    assert again.returncode == 2 and not (work / "out" / "thief.png").exists(), again.stderr


def test_skip_existing_and_explain_on_the_cluster(cluster, tmp_path):
    args = (
        "render",
        "scenes/minimal.yaml",
        "scenes/toon_sphere.yaml",
        "-o",
        str(tmp_path),
        "--size",
        "32x32",
    )
    first = run(*args, "--dask", cluster.address)
    assert first.returncode == 0, first.stderr
    stamps = {p: p.stat().st_mtime_ns for p in tmp_path.iterdir()}
    time.sleep(0.01)
    again = run(*args, "--dask", cluster.address, "--skip-existing", "--explain")
    assert again.returncode == 0, again.stderr
    assert {p: p.stat().st_mtime_ns for p in tmp_path.iterdir()} == stamps  # nothing rewritten
    assert "programs" in again.stdout.lower() and again.stdout.count(str(tmp_path)) == 2


def test_the_options_that_cannot_be_met_are_one_line_each(cluster, tmp_path):
    both = run("render", "scenes/minimal.yaml", "-o", str(tmp_path), "--jobs", "2", "--dask", cluster.address)
    assert both.returncode == 2 and both.stderr.strip().endswith("(choose one)"), both.stderr
    for address, why in [
        ("/no/such/scheduler.json", "neither a scheduler address (tcp://host:port) nor a scheduler file"),
        ("tcp://127.0.0.1:1", "no Dask scheduler answered within 1s"),
    ]:
        r = run(
            "render", "scenes/minimal.yaml", "-o", str(tmp_path), "--dask", address,
            env={"DASK_DISTRIBUTED__COMM__TIMEOUTS__CONNECT": "1s"},
        )  # fmt: skip
        assert r.returncode == 2, r.stderr
        assert r.stderr.startswith(f"error: --dask {address}: {why}") and r.stderr.count("\n") == 1, r.stderr
    assert not list(tmp_path.iterdir())


@pytest.mark.parametrize(
    ("count", "allowed_failures"),
    [
        (10, None),  # a scene a task; the scheduler reruns the lost ones (Dask's default tries)
        (40, "0"),  # two scenes a task, lost at once (KilledWorker): rerun one by one by the client
    ],
)
def test_a_worker_killed_mid_batch_loses_nothing(tmp_path, count, allowed_failures):
    """One of two workers is killed while it renders: its scenes are rendered by the other, and
    the batch is complete, every image as a local render writes it."""
    from lighthouse.jobs.cluster import RETRIED, chunk_size

    assert chunk_size(count, 2) == (1 if allowed_failures is None else 2)
    scenes = []
    for k in range(count):
        scene = tmp_path / f"s{k:02d}.yaml"
        scene.write_text(
            f"render: {{size: [{640 if count < 20 else 256}, 256], samples: 4}}\nshading: {{model: blinn-phong}}\n"
            f"objects: [{{mesh: sphere, detail: 6, material: {{color: [{k / count:.3f}, 0.5, 0.8]}}}}]\n"
        )
        scenes.append(str(scene))
    local = run("render", *scenes, "-o", str(tmp_path / "local"), "--jobs", "1")
    assert local.returncode == 0, local.stderr
    (tmp_path / "cluster").mkdir()
    config = (
        {}
        if allowed_failures is None
        else {"DASK_DISTRIBUTED__SCHEDULER__ALLOWED_FAILURES": allowed_failures}
    )
    with LocalCluster(tmp_path / "cluster", config=config) as c:
        batch = subprocess.Popen(
            [
                sys.executable,
                "-m",
                "lighthouse",
                "render",
                *scenes,
                "-o",
                str(tmp_path / "dask"),
                "--dask",
                c.address,
            ],
            cwd=ROOT,
            stdout=subprocess.PIPE,
            stderr=subprocess.PIPE,
            text=True,
        )
        with c.client() as client:
            victim = _busy_worker(client, "w1")
            c.kill("w1")
            assert batch.poll() is None  # mid-batch
            stdout, stderr = batch.communicate(timeout=300)
            assert victim not in client.scheduler_info()["workers"]  # it was lost, not finished
    assert batch.returncode == 0, stderr
    retried = [line for line in stderr.splitlines() if line.endswith(RETRIED)]
    if allowed_failures == "0":  # the lost tasks' scenes (two a task; the worker held one or more), each once
        assert len(retried) >= 2 and len(retried) % 2 == 0 and len(set(retried)) == len(retried), stderr
        assert all(line.startswith("warning: ") for line in retried), stderr
    else:  # the scheduler's own rerun is silent
        assert stderr == ""
    assert written(tmp_path / "dask") == written(tmp_path / "local")
    assert stdout.replace(str(tmp_path / "dask"), "OUT") == local.stdout.replace(
        str(tmp_path / "local"), "OUT"
    )


def _busy_worker(client, name: str, timeout: float = 120) -> str:
    """The address of the worker called ``name`` once it is rendering one of the batch's scenes."""
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        workers = client.scheduler_info()["workers"]
        address = next(a for a, w in workers.items() if w["name"] == name)
        if any(str(key).startswith("render_on_worker") for key in client.processing([address])[address]):
            return address
        time.sleep(0.02)
    raise AssertionError(f"{name} never ran a scene")
