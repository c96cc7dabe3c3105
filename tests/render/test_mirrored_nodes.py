"""A glTF node whose world matrix mirrors (a scale of -1 on one axis: CAD exports make the left
part from the right one so) keeps its faces' outward sides, as glTF 2.0 (3.7.4) asks: the
determinant's sign decides which winding faces forward, and the renderer tells GL so per draw.

Before, a mirrored closed mesh was culled from the wrong side and showed its inside (a box drew
at a quarter of its brightness: mean 0.0148 against 0.0591), and a mirrored two-sided quad seen
from behind was lit from its unlit side. The reference needs no change: it judges facing by the
object-space winding, which is the authored one.

The oracle: each shape is symmetric under x -> -x, so mirrored it is the same surface with the
same normals, and its image must be the unmirrored one's; both are also held to the reference."""

from __future__ import annotations

import numpy as np
import pytest

from lighthouse.exact.scene import reference_image
from lighthouse.scene import resolve, scene_from_text
from tests.mesh_builders import box_mesh, quad, write_gltf

BOX = """
camera: {{position: [0, 0, 4], target: [0, 0, 0]}}
lights: [{{type: point, position: [2, 2, 3]}}]
objects: [{{mesh: b.glb, rotate: [20, 30, 0]{extra}}}]
shading: {shading}
render: {{size: [64, 64]}}
"""
QUAD_FROM_BEHIND = """
camera: {{position: [0.3, 0.2, -3], target: [0, 0, 0]}}
lights: [{{type: point, position: [1, 1, -2]}}]
objects: [{{mesh: q.gltf}}]
shading: {shading}
render: {{size: [64, 64]}}
"""
SHADINGS = [
    "{space: world, precision: fragment}",
    "{space: world, precision: vertex}",
    "{space: screen, precision: fragment}",
]


def render(session, tmp_path, text: str):
    scene = resolve(scene_from_text(text, str(tmp_path / "s.yaml")))
    return session.render(scene), reference_image(scene)


# Measured here: mirrored against unmirrored, at most 3e-7 per-fragment and 2.1e-3 per-vertex (the
# mirror flips which diagonal Gouraud interpolates across); against the reference inside the
# silhouette, a mean of 8e-4 (fragment) and 1.8e-3 (vertex). Bounds are 3x those.
MIRROR_TOL = {"fragment": 1e-6, "vertex": 6.5e-3}
MEAN_TOL = {"fragment": 2.4e-3, "vertex": 5.5e-3}


def precision(shading: str) -> str:
    return "vertex" if "vertex" in shading else "fragment"


@pytest.mark.parametrize("shading", SHADINGS)
def test_a_mirrored_box_shows_its_outside(session, tmp_path, shading):
    images = {}
    for scale in ([1, 1, 1], [-1, 1, 1]):
        write_gltf(tmp_path / "b.glb", [box_mesh()], [{"mesh": 0, "scale": scale}])
        images[scale[0]], ref = render(session, tmp_path, BOX.format(extra="", shading=shading))
    assert np.abs(images[-1] - images[1]).max() <= MIRROR_TOL[precision(shading)]
    inside = ref.mask.reshape(64, 64)
    err = np.abs(images[-1][..., :3] - ref.rgba.reshape(64, 64, 4)[..., :3])[inside]
    assert err.mean() <= MEAN_TOL[precision(shading)], err.mean()


@pytest.mark.parametrize("shading", SHADINGS)
def test_a_mirrored_two_sided_quad_from_behind_is_lit_on_the_side_it_shows(session, tmp_path, shading):
    """Lit, its mean 0.108 (0.112 to 0.119 per-vertex), where its far side's would be 0.016."""
    images = {}
    for scale in ([1, 1, 1], [-1, 1, 1]):
        write_gltf(
            tmp_path / "q.gltf",
            [{**quad(), "material": 0}],
            [{"mesh": 0, "scale": scale}],
            [{"doubleSided": True}],
        )
        images[scale[0]], ref = render(session, tmp_path, QUAD_FROM_BEHIND.format(shading=shading))
        if precision(shading) == "fragment":  # measured: 1.3e-6 (world), 5.9e-5 (screen's G-buffer)
            expected = ref.rgba.reshape(64, 64, 4)[..., :3]
            np.testing.assert_allclose(images[scale[0]][..., :3], expected, atol=2e-4)
    means = [images[k][..., :3].mean() for k in (1, -1)]
    assert min(means) > 0.1 and abs(means[0] - means[1]) < 0.02, means


def test_a_mirrored_boxs_hull_outline_is_the_unmirrored_one(session, tmp_path):
    """The hull pass culls the faces toward the eye: for a mirrored box, the clockwise ones."""
    images = {}
    for scale in ([1, 1, 1], [-1, 1, 1]):
        write_gltf(tmp_path / "b.glb", [box_mesh()], [{"mesh": 0, "scale": scale}])
        text = BOX.format(extra=", outline: {method: hull, width: 3}", shading="{}")
        images[scale[0]], _ = render(session, tmp_path, text)
    np.testing.assert_allclose(images[-1], images[1], atol=1e-5)
