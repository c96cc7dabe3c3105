"""The physical model (glTF 2.0's metallic-roughness BRDF) per fragment against the exact
reference, dielectric and metal from roughness 0.1 to 1, on the finely tessellated sphere of
test_models_vs_reference.py; every space agreeing (check --spaces) as the other models do.

What remains per fragment is the mesh's own error (a facet's normal O(h^2) off the sphere's), which
the sharp highlights of low roughness magnify: the GGX lobe at roughness 0.1 is as narrow as a
Blinn-Phong exponent of 20 000. The bounds are 3x the RMSE measured for each (the ``over`` fraction
3x its measurement, or 0.1% where none was measured), in the displayable range (both clipped to
[0, 1]: the metal's highlight at roughness 0.1 peaks at 365).
"""

from __future__ import annotations

import pytest

from lighthouse.exact.scene import reference_image
from lighthouse.jobs.space_check import compare_spaces
from lighthouse.scene import resolve, scene_from_text
from tests.helpers import STEP, assert_close, covered
from tests.render.test_models_vs_reference import SCENE as CLASSIC

# test_models_vs_reference.py's scene (three lights, the detail-64 sphere), lit by the physical model
SCENE = CLASSIC.replace(
    "material: {{color: [0.8, 0.3, 0.2], ka: 0.1, kd: 0.7, ks: 0.5, shininess: 32}}",
    "material: {{color: [0.8, 0.3, 0.2], metallic: {metallic}, roughness: {roughness}}}",
).replace("model: {model}", "model: physical")

# (metallic, roughness): (RMSE measured in steps, fraction of pixels over one step measured)
MEASURED = {
    (0, 0.1): (0.130, 0.0013),
    (0, 0.3): (0.027, 0.0),
    (0, 0.6): (0.017, 0.0),
    (0, 1.0): (0.016, 0.0),
    (1, 0.1): (0.148, 0.0048),
    (1, 0.3): (0.099, 0.0059),
    (1, 0.6): (0.025, 0.0),
    (1, 1.0): (0.0074, 0.0),
}


def clipped(image):
    """An image's displayable range: what the comparison reads (linear, clipped to [0, 1])."""
    out = image.copy()
    out[..., :3] = out[..., :3].clip(0, 1)
    return out


@pytest.mark.parametrize(("metallic", "roughness"), list(MEASURED), ids=[f"m{m}-r{r}" for m, r in MEASURED])
def test_per_fragment_physical_matches_reference(session, metallic, roughness):
    scene = resolve(scene_from_text(SCENE.format(metallic=metallic, roughness=roughness)))
    gl, ref = session.render(scene), reference_image(scene)
    mask = covered(gl, ref.mask)
    assert mask.sum() > 0.3 * mask.size
    rmse, over = MEASURED[(metallic, roughness)]
    assert_close(
        f"physical-m{metallic}-r{roughness}",
        clipped(gl),
        clipped(ref.rgba),
        mask,
        rmse=3 * rmse * STEP,
        frac=max(3 * over, 0.001),
    )


def test_metal_and_roughness_move_the_image_as_they_should(session):
    """A guard on the comparison above: the parameters reach the shader (a metal has no diffuse, a
    rough lobe is dimmer at its peak), so agreement is not of the same image every time."""
    import numpy as np

    def peak_and_mean(m, r):
        img = session.render(resolve(scene_from_text(SCENE.format(metallic=m, roughness=r))))[..., :3]
        return float(img.max()), float(img.mean())

    assert peak_and_mean(0, 0.2)[0] > 2 * peak_and_mean(0, 0.8)[0]
    dark = session.render(resolve(scene_from_text(SCENE.format(metallic=1, roughness=1.0))))
    lit = session.render(resolve(scene_from_text(SCENE.format(metallic=0, roughness=1.0))))
    assert np.mean(dark[..., :3]) < 0.6 * np.mean(lit[..., :3])  # metal at roughness 1: no diffuse term


@pytest.mark.parametrize("precision", ["face", "vertex", "fragment"])
def test_every_space_agrees_at_every_precision(session, tmp_path, precision):
    """check --spaces: object, world, eye and screen within a step (screen space lights no
    per-vertex colour: three spaces there, as for every model)."""
    path = tmp_path / "s.yaml"
    path.write_text(SCENE.format(metallic=0.5, roughness=0.4).replace("detail: 64", "detail: 24"))
    report = compare_spaces(session, path, ["render.size=[96, 96]", f"shading.precision={precision}"])
    assert report.spaces == (3 if precision == "vertex" else 4)
    assert report.worst <= 1 and report.skewed == ()
