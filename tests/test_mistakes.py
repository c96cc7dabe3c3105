"""The first hour's mistakes page (docs/mistakes.md, issue #25): every command on it run as the
page runs it, from a folder holding the page's scenes and the examples, its output compared word
for word with the page's."""

from __future__ import annotations

import re
import subprocess
import sys
from pathlib import Path

import pytest

import lighthouse

PAGE = (Path(__file__).parents[1] / "docs" / "mistakes.md").read_text()
# (the file a block is, named by the sentence before it: a scene, or a mesh file) and each
# ```text block's command
SCENES = re.findall(r"`([\w.]+\.(?:yaml|obj))`[^\n]*?:\n\n```\w+\n(.*?)```", PAGE, re.S)
RUNS = re.findall(r"```text\n\$ (lighthouse [^\n]*)\n(.*?)```", PAGE, re.S)


@pytest.fixture(scope="module")
def folder(tmp_path_factory):
    where = tmp_path_factory.mktemp("mistakes")
    lighthouse.write_examples(where / "ex")
    for name, text in SCENES:
        (where / name).write_text(text)
    return where


def test_the_page_has_its_examples():
    assert len(SCENES) == 5 and len(RUNS) == 7


@pytest.mark.parametrize(("command", "said"), RUNS, ids=[c for c, _ in RUNS])
def test_each_command_says_what_the_page_says(folder, command, said):
    args = command.split()[1:]
    r = subprocess.run(
        [sys.executable, "-m", "lighthouse", *args], cwd=folder, capture_output=True, text=True, timeout=300
    )
    shown = (r.stderr + r.stdout).splitlines()  # messages first, then the written paths
    assert shown == said.rstrip("\n").splitlines(), r.stderr
    assert r.returncode == (2 if said.startswith("error:") else 0)


def test_the_hex_colour_the_page_gives_is_the_one_read():
    from lighthouse.scene import scene_from_text

    color = (
        scene_from_text("objects: [{mesh: sphere, material: {color: '#e64d33'}}]\n")
        .scene.objects[0]
        .material.color
    )
    shown = [float(x) for x in re.search(r"`color: '#e64d33'` is \[([^\]]+)\]", PAGE).group(1).split(",")]
    assert color == pytest.approx(shown, rel=2e-3)
