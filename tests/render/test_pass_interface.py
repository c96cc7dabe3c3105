"""The frame's passes share one interface (lighthouse/frame/passes.py): each is built from the
frame's one PassResources, the frame's list comes from the pass table alone, and what a pass makes
for a later one is published in the draw's outputs. A pass added to the table alone runs, in its
place, and sees what the passes before it published."""

from __future__ import annotations

from typing import ClassVar

import pytest

from lighthouse.frame import passes
from lighthouse.frame.passes import IMAGE, SHADOW_ATLAS, Pass, PassResources
from lighthouse.scene import resolve, scene_from_text

SCENE = """
lights: [{{type: directional, direction: [-0.5, -1, -0.3], shadow: {shadow}}}]
objects: [{{mesh: sphere, translate: [0, 1, 0]}}, {{mesh: plane, scale: 3}}]
render: {{size: [32, 32]}}
"""


def test_every_pass_has_the_interface_and_the_frame_lists_the_table(session):
    frame = session.frame
    assert [type(p) for p in frame.passes] == list(passes.pass_types())
    for p in frame.passes:
        assert isinstance(p, Pass), type(p).__name__
        assert not hasattr(p, "shadows")  # nothing wired between passes from outside


class Recorder:
    """A pass of a test's own: draws nothing, keeps the keys of the outputs it found."""

    name, covers = "recorder", False
    seen: ClassVar[list] = []

    def __init__(self, res: PassResources) -> None:
        assert isinstance(res, PassResources)

    @staticmethod
    def wanted(scene) -> bool:
        return True

    def plan(self, scene):
        return None

    def run(self, scene, target, outputs) -> None:
        Recorder.seen.append(sorted(outputs))

    def forget(self, keep=None) -> None: ...

    def drop_program(self, program) -> None: ...

    def release(self) -> None: ...


@pytest.mark.parametrize(("shadow", "published"), [("true", [SHADOW_ATLAS]), ("false", [])])
def test_a_pass_added_to_the_table_runs_and_reads_what_the_passes_before_it_published(
    monkeypatch, shadow, published
):
    from lighthouse.frame import Renderer, frame

    table = passes.pass_types()
    extended = lambda: (table[0], Recorder, *table[1:])  # noqa: E731 - the table, one entry more
    monkeypatch.setattr(passes, "pass_types", extended)
    monkeypatch.setattr(frame, "pass_types", extended)
    Recorder.seen = []
    s = Renderer()
    try:
        result = s.draw(resolve(scene_from_text(SCENE.format(shadow=shadow))))
    finally:
        s.close()
    assert Recorder.seen == [published]  # after the shadow pass, before the lighting
    assert "recorder" in result.passes
    assert isinstance(Recorder(PassResources(None, None, None, None)), Pass)
    assert IMAGE not in published  # only the post-process publishes the image the frame reads
