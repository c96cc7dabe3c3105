"""No NaN or Inf ever reaches the image, and no specular where N.L <= 0."""

from __future__ import annotations

import numpy as np
import pytest

from lighthouse.scene import resolve, scene_from_text


def render(session, text):
    return session.render(resolve(scene_from_text(text)))


@pytest.mark.parametrize("model", ["lambert", "half-lambert", "phong", "blinn-phong"])
@pytest.mark.parametrize("precision", ["face", "vertex", "fragment"])
def test_shininess_zero_and_light_on_the_surface_stay_finite(session, model, precision):
    text = f"""
camera: {{position: [0, 0, 3]}}
lights:
  - {{type: point, position: [0, 0, 1], attenuation: [0, 0, 1]}}   # exactly on the sphere
  - {{type: spot, position: [1, 0, 0], direction: [-1, 0, 0], inner: 20, outer: 20}}
  - {{type: directional, direction: [0, -0.2, -1]}}
objects: [{{mesh: sphere, detail: 16, material: {{shininess: 0}}}}]
shading: {{model: {model}, precision: {precision}}}
render: {{size: [64, 64], background: [0, 0, 0, 0]}}
"""
    img = render(session, text)
    assert np.isfinite(img).all()
    assert img[..., :3].max() > 0


def test_degenerate_and_zero_normal_triangles_stay_finite(session, tmp_path):
    # Zero-area triangles, a vertex with a zero normal, and a triangle whose normals face away.
    (tmp_path / "bad.obj").write_text(
        "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 2 0 0\nv -1 -1 0\nv 1 -1 0\n"
        "vn 0 0 0\nvn 0 0 1\nvn 0 0 -1\n"
        "f 1//1 2//2 3//2\nf 1//2 2//2 4//2\nf 1//1 1//1 1//1\nf 5//3 6//3 1//3\n"
    )
    (tmp_path / "s.yaml").write_text(
        "objects: [{mesh: bad.obj}]\nrender: {size: [64, 64], background: [0, 0, 0, 0]}\n"
    )
    from lighthouse.scene import load_scene

    for precision in ("face", "vertex", "fragment"):
        scene = resolve(load_scene(tmp_path / "s.yaml", [f"shading.precision={precision}"]))
        img = session.render(scene)
        assert np.isfinite(img).all(), precision
        assert (img[..., 3] > 0).sum() > 50


def test_no_specular_where_the_light_is_behind_the_surface(session):
    """A plane lit from below and seen from above: N.L < 0 everywhere, so phong gives ambient only
    (a specular term (V.R)^a would be positive here without the N.L guard)."""
    text = """
camera: {position: [0, 3, 0.01], target: [0, 0, 0]}
lights: [{type: point, position: [0, -0.05, 0]}]
objects: [{mesh: plane, material: {color: [0.5, 0.5, 0.5], ka: 0.1, ks: 1, shininess: 1}}]
shading: {model: phong, two_sided: false}
render: {size: [64, 64], background: [0, 0, 0, 0]}
"""
    img = render(session, text)
    lit = img[..., :3][img[..., 3] > 0]
    np.testing.assert_allclose(lit, 0.05, atol=1e-6)  # ka * albedo, nothing more
