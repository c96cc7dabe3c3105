"""Why nothing is visible (lighthouse/scene/framing.why_nothing_visible), each answer from a scene
whose geometry says it: a camera at the origin looking down -z, fov 60 (the view's half-height at
distance d is d tan 30 = 0.577 d), a 64x32 frame (aspect 2), near 0.1 and far 10; one small
sphere (radius 0.2) placed where the answer is."""

from __future__ import annotations

import pytest

from lighthouse.scene import resolve, scene_from_text
from lighthouse.scene.framing import why_nothing_visible

CAMERA = "camera: {{position: [0, 0, 0], target: [0, 0, -1], fov: 60, near: {near}, far: 10{extra}}}\n"


def why(*spheres, near: float = 0.1, extra: str = "") -> str:
    objects = "".join(f"  - {{mesh: sphere, scale: 0.2, translate: {list(p)}}}\n" for p in spheres)
    sc = resolve(
        scene_from_text(
            CAMERA.format(near=near, extra=extra) + "objects:\n" + objects + "render: {size: [64, 32]}\n"
        )
    )
    return why_nothing_visible(sc.nodes, sc.view, 64 / 32)


@pytest.mark.parametrize(
    "where, answer",
    [
        ((0, 0, 5), "every object is behind the camera"),
        ((0, 0, -20), "every object is beyond the far plane (camera.near 0.1, far 10)"),
        ((-10, 0, -5), "every object is outside the view, to its left"),  # half-width at 5: 5.77
        ((10, 0, -5), "every object is outside the view, to its right"),
        ((0, -5, -5), "every object is outside the view, below it"),  # half-height at 5: 2.89
        ((0, 5, -5), "every object is outside the view, above it"),
        ((3, 0, -5), "the objects are outside the view or smaller than a pixel"),  # inside: 3 < 5.77
        ((0, 2.5, -5), "the objects are outside the view or smaller than a pixel"),  # 2.5 < 2.89
        # Near the eye the view is narrow: half-width at 0.5 is 0.577, the sphere spans x -1.1 to -0.7.
        ((-0.9, 0, -0.5), "every object is outside the view, to its left"),
    ],
)
def test_each_answer_from_where_the_object_is(where, answer):
    assert why(where) == answer


def test_nearer_than_the_near_plane():
    assert why((0, 0, -0.5), near=1) == "every object is nearer than the near plane (camera.near 1, far 10)"


def test_a_side_counts_the_objects_behind_the_camera_as_out_of_it():
    assert why((0, 0, 5), (-10, 0, -5)) == "every object is outside the view, to its left"
    assert why((-10, 0, -5), (10, 0, -5)) == "the objects are outside the view or smaller than a pixel"


def test_an_orthographic_view_is_as_high_as_its_height():
    ortho = ", projection: orthographic, height: 4"  # half-height 2 at every distance
    assert why((0, 2.5, -5), extra=ortho) == "every object is outside the view, above it"
    assert why((0, 1.6, -9), extra=ortho) == "the objects are outside the view or smaller than a pixel"
    assert why((4.5, 0, -5), extra=ortho) == "every object is outside the view, to its right"  # half-width 4
