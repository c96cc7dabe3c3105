"""The eases (lighthouse/scene/eases.py) at the times where a slip shows: exactly at each key, past
the last of three keys, at a jump (two keys at one time), and the weights' own values, worked out
here from the definitions in the table's docs (linear u, smooth 3u^2 - 2u^3, step 0)."""

from __future__ import annotations

import pytest

from lighthouse.scene.eases import mix, value_at

KEYS = [(0.0, 10), (1.0, 20), (3.0, 60)]  # integers: a key's value must come back as written


@pytest.mark.parametrize("ease", ["linear", "smooth", "step"])
def test_each_key_time_gives_its_own_value_exactly(ease):
    for t, v in KEYS:
        got = value_at(KEYS, ease, t)
        assert got == v and type(got) is int, (ease, t, got)


@pytest.mark.parametrize("ease", ["linear", "smooth", "step"])
def test_values_are_held_outside_the_keys(ease):
    assert value_at(KEYS, ease, -5.0) == 10
    assert value_at(KEYS, ease, 3.5) == 60 and value_at(KEYS, ease, 1e9) == 60  # the last, not the second


def test_between_keys_by_hand():
    # t = 2: halfway from the key at 1 (20) to the key at 3 (60), u = 0.5.
    assert value_at(KEYS, "linear", 2.0) == pytest.approx(40.0)
    assert value_at(KEYS, "smooth", 2.0) == pytest.approx(40.0)  # 3/4 - 2/8 = 1/2
    # u = 0.25: smooth weight 3/16 - 2/64 = 0.15625, so 20 + 40 * 0.15625 = 26.25.
    assert value_at(KEYS, "linear", 1.5) == pytest.approx(30.0)
    assert value_at(KEYS, "smooth", 1.5) == pytest.approx(26.25)
    assert value_at(KEYS, "step", 2.999) == 20  # held until the next key


def test_a_jump_takes_the_later_keys_value_at_its_time():
    keys = [(0.0, 0.0), (1.0, 1.0), (1.0, 5.0), (2.0, 7.0)]
    assert value_at(keys, "linear", 0.5) == pytest.approx(0.5)
    assert value_at(keys, "linear", 1.0) == 5.0
    assert value_at(keys, "linear", 1.5) == pytest.approx(6.0)
    assert value_at(keys, "step", 1.0) == 5.0


def test_mix_gives_the_keys_themselves_at_the_ends():
    assert mix(3, 5, 1.0) == 5 and type(mix(3, 5, 1.0)) is int
    assert mix(3, 5, 0.0) == 3 and type(mix(3, 5, 0.0)) is int
    assert mix(0.1, 0.7, 1.0) == 0.7  # exactly: 0.1 + (0.7 - 0.1) is 0.7000000000000001
    assert mix([0, 2], [4, 6], 0.25) == [1.0, 3.0]
    with pytest.raises(ValueError):
        mix([0, 2], [4], 0.5)  # lists of other lengths are refused, not cut short
