"""Array jobs (lighthouse/shards.py, issue #13): ``--shard K/N`` and the parts Slurm array tasks and
Kubernetes indexed jobs pick from their environments partition every batch exactly once."""

from __future__ import annotations

import itertools
import random

import pytest

from lighthouse.errors import SceneError
from lighthouse.shards import Shard, parse_shard, select
from tests.helpers import run_cli


def test_every_batch_is_partitioned_exactly_once():
    rng = random.Random(4)
    for size, count in itertools.product(range(0, 23), range(1, 8)):
        keys = [f"scenes/s{rng.randrange(1000):03d}.yaml" for _ in range(size)]
        parts = [select(keys, Shard(k, count, "--shard")) for k in range(count)]
        flat = sorted(i for part in parts for i in part)
        assert flat == list(range(size))  # every item once
        lengths = [len(p) for p in parts]
        assert max(lengths, default=0) - min(lengths, default=0) <= 1
        shuffled = keys[:]
        rng.shuffle(shuffled)  # the same scenes given in another order: the same parts, by path
        again = [sorted(shuffled[i] for i in select(shuffled, Shard(k, count, "x"))) for k in range(count)]
        assert again == [sorted(keys[i] for i in p) for p in parts]


@pytest.mark.parametrize(
    ("option", "env", "expected"),
    [
        ("2/5", {}, (2, 5, "--shard")),
        ("0/1", {}, (0, 1, "--shard")),
        (
            None,
            {"SLURM_ARRAY_TASK_ID": "7", "SLURM_ARRAY_TASK_MIN": "5", "SLURM_ARRAY_TASK_COUNT": "4"},
            (2, 4, "SLURM_ARRAY_TASK_ID"),
        ),
        ("auto", {"SLURM_ARRAY_TASK_ID": "3", "SLURM_ARRAY_TASK_COUNT": "8"}, (3, 8, "SLURM_ARRAY_TASK_ID")),
        ("auto/6", {"JOB_COMPLETION_INDEX": "5"}, (5, 6, "JOB_COMPLETION_INDEX")),
        (
            "auto",
            {"JOB_COMPLETION_INDEX": "1", "LIGHTHOUSE_SHARD_COUNT": "3"},
            (1, 3, "JOB_COMPLETION_INDEX"),
        ),
    ],
)
def test_the_part_from_the_option_or_the_environment(option, env, expected):
    shard = parse_shard(option, env)
    assert (shard.index, shard.count, shard.source) == expected


@pytest.mark.parametrize(
    ("option", "env", "says"),
    [
        ("5/5", {}, "K must be in 0..N-1"),
        ("1/0", {}, "K must be in 0..N-1"),
        ("a/b", {}, "expected K/N"),
        ("auto", {}, "no array task here"),
        ("auto", {"JOB_COMPLETION_INDEX": "2"}, "names no part count"),
        ("auto/3", {"JOB_COMPLETION_INDEX": "x"}, "is not a whole number"),
        (None, {"SLURM_ARRAY_TASK_ID": "1"}, "without SLURM_ARRAY_TASK_COUNT"),
    ],
)
def test_a_wrong_part_is_an_error(option, env, says):
    with pytest.raises(SceneError, match=says):
        parse_shard(option, env)
    assert parse_shard(None, {}) is None  # no option, no array task: the whole batch


def test_shards_render_the_batch_once_and_a_slurm_task_picks_its_own(tmp_path, monkeypatch, capsys):
    for i in range(7):
        (tmp_path / f"s{i}.yaml").write_text("objects: [{mesh: cube}]\nrender: {size: [8, 8]}\n")
    scenes = [str(tmp_path / f"s{i}.yaml") for i in (3, 0, 6, 1, 5, 2, 4)]  # any order: parts by path
    out = tmp_path / "out"
    printed = []
    for k in range(3):
        assert run_cli("render", *scenes, "-o", f"{out}/", "--shard", f"{k}/3", "--jobs", "1") == 0
        printed += capsys.readouterr().out.split()
    assert sorted(printed) == sorted(str(out / f"s{i}.png") for i in range(7))  # each once
    monkeypatch.setenv("SLURM_ARRAY_TASK_ID", "11")
    monkeypatch.setenv("SLURM_ARRAY_TASK_MIN", "10")
    monkeypatch.setenv("SLURM_ARRAY_TASK_COUNT", "3")
    assert run_cli("render", *scenes, "-o", f"{tmp_path}/slurm/", "--explain", "--jobs", "1") == 0
    text = capsys.readouterr().out
    assert "shard 1/3 (from SLURM_ARRAY_TASK_ID): 2 of 7 items" in text
    assert sorted(p.name for p in (tmp_path / "slurm").iterdir()) == ["s1.png", "s4.png"]  # ranks 1, 4
