"""A batch split into N disjoint parts for array jobs (issue #13): ``--shard K/N`` (0-based), or the
part a Slurm array task or a Kubernetes indexed job was given, read from its environment.

The parts are deterministic across machines: the batch is ordered by scene path (as given), and
item i belongs to part i mod N, so every item is in exactly one part (tested) and the parts' sizes
differ by at most one. No scheduler of our own: the engine starts the N tasks, each renders its
part.
"""

from __future__ import annotations

import os
from collections.abc import Mapping, Sequence
from dataclasses import dataclass

from lighthouse.errors import SceneError

COUNT_VARIABLE = "LIGHTHOUSE_SHARD_COUNT"  # a Kubernetes indexed job's part count (its completions)


@dataclass(frozen=True)
class Shard:
    index: int  # K, 0-based
    count: int  # N
    source: str  # where it came from: "--shard", "SLURM_ARRAY_TASK_ID", "JOB_COMPLETION_INDEX"

    def describe(self, selected: int, total: int) -> str:
        return f"shard {self.index}/{self.count} (from {self.source}): {selected} of {total} items"


def _int(env: Mapping[str, str], name: str) -> int:
    try:
        return int(env[name])
    except ValueError:
        raise SceneError(f"{name}={env[name]!r} is not a whole number") from None


def _from_environment(env: Mapping[str, str], count: int | None) -> Shard | None:
    if "SLURM_ARRAY_TASK_ID" in env:
        task = _int(env, "SLURM_ARRAY_TASK_ID")
        low = _int(env, "SLURM_ARRAY_TASK_MIN") if "SLURM_ARRAY_TASK_MIN" in env else 0
        n = (
            count
            if count is not None
            else (_int(env, "SLURM_ARRAY_TASK_COUNT") if "SLURM_ARRAY_TASK_COUNT" in env else None)
        )
        if n is None:
            raise SceneError("a Slurm array task without SLURM_ARRAY_TASK_COUNT: give --shard auto/N")
        return _checked(Shard(task - low, n, "SLURM_ARRAY_TASK_ID"))
    if "JOB_COMPLETION_INDEX" in env:
        n = count if count is not None else (_int(env, COUNT_VARIABLE) if COUNT_VARIABLE in env else None)
        if n is None:
            raise SceneError(
                f"a Kubernetes indexed job (JOB_COMPLETION_INDEX) names no part count: give --shard auto/N "
                f"or set {COUNT_VARIABLE} (the job's completions)"
            )
        return _checked(Shard(_int(env, "JOB_COMPLETION_INDEX"), n, "JOB_COMPLETION_INDEX"))
    return None


def _checked(shard: Shard) -> Shard:
    if shard.count < 1 or not 0 <= shard.index < shard.count:
        raise SceneError(
            f"shard {shard.index}/{shard.count} (from {shard.source}): K must be in 0..N-1 and N at least 1"
        )
    return shard


def parse_shard(option: str | None, env: Mapping[str, str] | None = None) -> Shard | None:
    """The part to render: ``--shard K/N``, ``--shard auto/N`` or ``auto`` (from the environment),
    or with no option a Slurm array task's own; None: the whole batch."""
    env = os.environ if env is None else env
    if option is None:
        return _from_environment(env, None) if "SLURM_ARRAY_TASK_ID" in env else None
    k, slash, n = option.partition("/")
    if k == "auto":
        count = None
        if slash:
            if not n.isdigit():
                raise SceneError(f"--shard {option}: expected auto/N with N a whole number")
            count = int(n)
        shard = _from_environment(env, count)
        if shard is None:
            raise SceneError(
                f"--shard {option}: no array task here "
                "(neither SLURM_ARRAY_TASK_ID nor JOB_COMPLETION_INDEX is set)"
            )
        return shard
    if not (slash and k.isdigit() and n.isdigit()):
        raise SceneError(f"--shard {option}: expected K/N (0-based, e.g. 0/4), or auto/N")
    return _checked(Shard(int(k), int(n), "--shard"))


def select(keys: Sequence[str], shard: Shard | None) -> list[int]:
    """The positions (in the batch as given) of the items of ``shard``: the batch ordered by
    ``keys`` (scene paths), item i of that order in part i mod N."""
    if shard is None:
        return list(range(len(keys)))
    order = sorted(range(len(keys)), key=lambda i: (keys[i], i))
    return sorted(i for rank, i in enumerate(order) if rank % shard.count == shard.index)
