"""The example job files in docs/jobs (issue #13), checked, not run: the Slurm script is valid bash
whose #SBATCH lines are options sbatch knows, and its array size is what the render's parts come
from; the Kubernetes file is an indexed Job whose completions equal the shard count it gives, and
whose command uses the flags render has."""

from __future__ import annotations

import re
import subprocess
from pathlib import Path

import yaml

from lighthouse.cli import cli
from lighthouse.shards import COUNT_VARIABLE

JOBS = Path(__file__).parents[1] / "docs" / "jobs"
SBATCH_OPTIONS = {"job-name", "array", "cpus-per-task", "mem", "time", "requeue", "output", "partition", "gres"}


def render_flags() -> set[str]:
    command = cli.get_command(None, "render")
    return {opt for p in command.params for opt in getattr(p, "opts", [])}


def test_the_slurm_script_is_valid():
    path = JOBS / "slurm.sbatch"
    subprocess.run(["bash", "-n", str(path)], check=True)  # syntax only
    text = path.read_text()
    options = dict(re.findall(r"^#SBATCH --([a-z-]+)(?:=(\S+))?", text, re.M))
    assert options and set(options) <= SBATCH_OPTIONS, set(options) - SBATCH_OPTIONS
    low, high = map(int, options["array"].split("-"))
    assert (low, high) == (0, 15)
    used = set(re.findall(r"\s(--[a-z-]+)", text.split("srun", 1)[1]))
    assert used <= render_flags(), used - render_flags()


def test_the_kubernetes_job_is_an_indexed_job_of_as_many_parts():
    job = yaml.safe_load((JOBS / "kubernetes-job.yaml").read_text())
    assert job["apiVersion"] == "batch/v1" and job["kind"] == "Job"
    spec = job["spec"]
    assert spec["completionMode"] == "Indexed"
    container = spec["template"]["spec"]["containers"][0]
    env = {e["name"]: e["value"] for e in container["env"]}
    assert int(env[COUNT_VARIABLE]) == spec["completions"]
    line = container["args"][0]
    render = line.split("lighthouse render", 1)[1]
    used = set(re.findall(r"\s(--[a-z-]+)", render))
    assert "--shard" in used and used <= render_flags(), used - render_flags()
    assert spec["template"]["spec"]["restartPolicy"] in ("Never", "OnFailure")
