"""Degenerate and zero-area triangles in a mesh file: finite, and they add nothing to the image.

The file mixes a good quad (two triangles) with every kind of degenerate triangle: collinear
vertices, a repeated index, all three indices equal, a needle of area 2.5e-10 (0 in float32),
near-coincident vertices (merged by trimesh), and vertices used only by degenerate faces (their
area-weighted normal is 0: ``safe_normalize`` turns that into no light instead of NaN).

Measured: with every model and precision the image is identical (0.0 difference) to the good quad
alone. A file of degenerate triangles only rendered an empty frame, without error or warning,
where README promises an error for a "faceless" mesh file (faces of zero area passed that check);
now it is that error, naming the file.
"""

from __future__ import annotations

import numpy as np
import pytest

from lighthouse.scene import load_scene, resolve

GOOD = "v -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\nf 1 2 3\nf 1 3 4\n"
DEGENERATE = (
    "v 0 0 0\n"  # 5: the quad's centre, used by degenerate faces only
    "v 2 2 0\n"  # 6
    "v 0.5 0.5 0\nv 0.5 0.5 1e-12\nv 0.5000001 0.5 0\n"  # 7-9: near-coincident
    "v 0 0.3 0.5\nv 1 0.3 0.5\nv 0.5 0.3000000005 0.5\n"  # 10-12: a needle, area 2.5e-10
    "f 1 5 3\n"  # collinear (on the quad's diagonal)
    "f 5 5 5\n"  # one point
    "f 1 1 2\n"  # repeated index
    "f 1 6 3\n"  # collinear, past the quad
    "f 7 8 9\nf 7 7 8\n"  # collapse when merged
    "f 10 11 12\n"  # the needle
)
ONLY_DEGENERATE = "v 0 0 0\nv 1 0 0\nv 2 0 0\nv 0 1 0\nf 1 2 3\nf 1 1 1\nf 4 4 1\n"

SCENE = """objects: [{{mesh: {mesh}}}]
camera: {{position: [0.3, 0.2, 4], target: [0, 0, 0]}}
lights: [{{type: point, position: [1, 2, 3]}}, {{type: spot, position: [0, 0, 2], direction: [0, 0, -1]}}]
render: {{size: [64, 64], background: [0, 0, 0, 0]}}
"""

MODELS = ["lambert", "half-lambert", "phong", "blinn-phong", "cel", "gooch", "cel-gooch"]


@pytest.fixture(scope="module")
def files(tmp_path_factory):
    d = tmp_path_factory.mktemp("degenerate")
    (d / "good.obj").write_text(GOOD)
    (d / "mixed.obj").write_text(GOOD + DEGENERATE)
    (d / "only.obj").write_text(ONLY_DEGENERATE)
    for stem in ("good", "mixed", "only"):
        (d / f"{stem}.yaml").write_text(SCENE.format(mesh=f"{stem}.obj"))
    return d


def _render(session, path, precision, model):
    overrides = [f"shading.precision={precision}", f"shading.model={model}"]
    scene = resolve(load_scene(path, overrides), session.resources)  # each file read once
    return scene, session.render(scene)


@pytest.mark.parametrize("precision", ["face", "vertex", "fragment"])
@pytest.mark.parametrize("model", MODELS)
def test_degenerate_triangles_add_nothing(session, files, model, precision):
    scene, mixed = _render(session, files / "mixed.yaml", precision, model)
    _, good = _render(session, files / "good.yaml", precision, model)
    assert len(scene.nodes[0].mesh.faces) > 2  # the degenerate faces are still there, and drawn
    assert np.isfinite(mixed).all()
    covered = mixed[..., 3] > 0
    assert covered.sum() > 1000  # the quad: about 38 x 38 pixels
    # Identical to the good quad alone (tolerance 1e-6 for float rounding; measured 0).
    assert np.abs(mixed - good).max() < 1e-6


def test_a_file_of_degenerate_triangles_only_is_a_clear_error(files):
    """Measured before the guard: an empty frame, and nothing said about it."""
    from lighthouse.errors import SceneError
    from lighthouse.scene import load_scene

    with pytest.raises(SceneError, match=r"objects\[0\]\.mesh: mesh file .* has no face of non-zero area"):
        resolve(load_scene(files / "only.yaml"))
