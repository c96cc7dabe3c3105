"""``lighthouse render``'s own options (the scene argument and the options it shares are the
command's), joined to it by one decorator, and --jobs's default."""

from __future__ import annotations

import os

import click

from lighthouse import DISTRIBUTION
from lighthouse.cli.options import glsl_option, set_option
from lighthouse.output.formats import NAMES
from lighthouse.shards import COUNT_VARIABLE

# --jobs when not given: 2 processes (where there are 2 cores) for batches of 8 scenes or more.
# Measured here (make bench, 100 scenes of 512x512): 2 took 0.88x the time of 1; each process
# starts lighthouse and a context (about 0.4 s), which a shorter batch does not repay.
JOBS_DEFAULT = min(2, os.cpu_count() or 1)
JOBS_MIN_SCENES = 8


def default_jobs(scenes: int) -> int:
    """Worker processes when --jobs is not given: JOBS_DEFAULT (measured in make bench), for a
    batch long enough to repay starting them (each loads lighthouse and makes a context)."""
    return JOBS_DEFAULT if scenes >= JOBS_MIN_SCENES else 1


OPTIONS = (
    click.option(
        "-o",
        "--output",
        "out",
        type=click.Path(),  # a str: a Path would drop the trailing slash that asks for a folder
        default=None,
        help="Output file for one scene (a .png or .exr suffix names the format; none: the format's is "
        "added), or folder for several (each <scene stem>.<format>; two scenes may not write one file). "
        "Default: .",
    ),
    click.option("--size", default=None, metavar="WxH", help="Override render.size, e.g. 1024x768."),
    click.option(
        "--format",
        "fmt",
        type=click.Choice(NAMES),
        default=None,
        help="Override render.format (default: the -o suffix, else the scene's).",
    ),
    set_option,
    glsl_option,
    click.option(
        "--explain",
        is_flag=True,
        help="Print each object's tessellation (and detail: auto's choice), the "
        "programs and passes, and what was not compiled.",
    ),
    click.option(
        "--strict",
        is_flag=True,
        help="Fail a scene (exit 1, nothing written) whose image shows nothing, instead of warning.",
    ),
    click.option(
        "-j",
        "--jobs",
        type=click.IntRange(1, 256),
        default=None,
        help="Worker processes, each with its own context, sharing the batch (default: "
        f"{JOBS_DEFAULT} for {JOBS_MIN_SCENES} scenes or more, else 1); the images are those of --jobs 1.",
    ),
    click.option(
        "--dask",
        "dask",
        default=None,
        metavar="ADDRESS",
        envvar="LIGHTHOUSE_DASK",
        help="Render on the workers of a running Dask cluster: its scheduler's address (tcp://host:port) "
        "or scheduler file. The workers write the images, so they must see this folder at the same path "
        f"(a shared filesystem). Needs the extra: pip install '{DISTRIBUTION}[dask]'. Env: LIGHTHOUSE_DASK.",
    ),
    click.option(
        "--skip-existing",
        is_flag=True,
        help="Keep an output that already holds this scene's hash (its settings, GLSL, the files it "
        "read and the version): a batch resumed after a crash or a preempted array task renders only "
        "what is missing or changed.",
    ),
    click.option(
        "--shard",
        default=None,
        metavar="K/N",
        help="Render the K-th (0-based) of N disjoint parts of the batch (by scene path); auto/N or auto: "
        "the part of this Slurm array task or Kubernetes indexed job (a Slurm array task picks its own "
        f"part without the option). Env for Kubernetes' count: {COUNT_VARIABLE}.",
    ),
    click.option(
        "-v", "--verbose", is_flag=True, help="Report the context, program cache and timings on stderr."
    ),
)


def render_options(command):
    """-o, --size, --format, --set, --glsl, --explain, --strict, --jobs, --dask, --skip-existing,
    --shard and --verbose, in that order in the help."""
    for option in reversed(OPTIONS):
        command = option(command)
    return command
