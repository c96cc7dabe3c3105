"""material.emissive: light the surface gives off, added after lighting for every model, at every
precision and in every space, in the renderer and the reference alike; a glTF's emissiveFactor
times KHR_materials_emissive_strength. Worked by hand: under a light of intensity 0 a Lambert
surface (no ambient term) shows its emissive colour and nothing else."""

from __future__ import annotations

import json

import numpy as np
import pytest

from lighthouse.exact.scene import reference_image
from lighthouse.scene import load_scene, resolve, scene_from_text
from tests.mesh_builders import quad, write_gltf

EMISSIVE = (0.5, 0.25, 0.125)
DARK = """
camera: {{position: [0, 0, 4], target: [0, 0, 0]}}
lights: [{{type: directional, direction: [0, 0, -1], intensity: 0}}]
objects: [{{mesh: sphere, material: {{emissive: {e}}}}}]
shading: {{model: lambert, precision: {precision}, space: {space}}}
render: {{size: [32, 32], background: [0, 0, 0, 0]}}
"""


@pytest.mark.parametrize(
    ("precision", "space"),
    [("fragment", "world"), ("vertex", "eye"), ("face", "object"), ("fragment", "screen")],
)
def test_an_unlit_surface_shows_its_emissive_colour(session, precision, space):
    scene = resolve(scene_from_text(DARK.format(e=list(EMISSIVE), precision=precision, space=space)))
    image, ref = session.render(scene), reference_image(scene)
    covered = image[..., 3] == 1
    assert covered.sum() > 100
    # measured: exact (0) but per vertex (3e-8, the interpolation of equal values); asserted 5e-5
    np.testing.assert_allclose(image[..., :3][covered], [EMISSIVE] * int(covered.sum()), atol=5e-5)
    np.testing.assert_allclose(ref.rgba[..., :3][ref.mask], [EMISSIVE] * int(ref.mask.sum()), rtol=1e-12)


def test_black_compiles_nothing():
    from lighthouse.shaders.features import program_features

    dark = resolve(scene_from_text(DARK.format(e=[0, 0, 0], precision="fragment", space="world")))
    lit = resolve(scene_from_text(DARK.format(e=list(EMISSIVE), precision="fragment", space="world")))
    assert "USE_EMISSIVE" not in program_features(dark, dark.nodes[0]).defines()
    assert "USE_EMISSIVE" in program_features(lit, lit.nodes[0]).defines()


def test_a_gltf_emissive_factor_times_its_strength(tmp_path):
    materials = [
        {
            "emissiveFactor": [0.5, 0.25, 0.125],
            "extensions": {"KHR_materials_emissive_strength": {"emissiveStrength": 4}},
        },
        {"emissiveFactor": [0.5, 0.25, 0.125]},
    ]
    path = write_gltf(
        tmp_path / "m.gltf",
        [{**quad(), "material": 0}, {**quad(), "material": 1}],
        [{"mesh": 0}, {"mesh": 1}],
        materials,
    )
    doc = json.loads(path.read_text())
    doc["extensionsUsed"] = ["KHR_materials_emissive_strength"]
    path.write_text(json.dumps(doc))
    (tmp_path / "s.yaml").write_text("objects: [{mesh: m.gltf}]\n")
    strong, plain = resolve(load_scene(tmp_path / "s.yaml")).nodes
    assert strong.material.emissive == (2.0, 1.0, 0.5) and plain.material.emissive == EMISSIVE
    assert "emissive" not in " ".join(strong.unused)  # drawn now; only a texture would not be


def test_a_strength_that_is_not_a_number_is_the_files_error(tmp_path):
    from lighthouse.errors import SceneError

    bad = {
        "emissiveFactor": [1, 1, 1],
        "extensions": {"KHR_materials_emissive_strength": {"emissiveStrength": "x"}},
    }
    write_gltf(tmp_path / "m.gltf", [{**quad(), "material": 0}], [{"mesh": 0}], [bad])
    (tmp_path / "s.yaml").write_text("objects: [{mesh: m.gltf}]\n")
    with pytest.raises(SceneError) as exc:
        resolve(load_scene(tmp_path / "s.yaml"))
    assert str(exc.value).endswith(
        "materials[0].extensions.KHR_materials_emissive_strength.emissiveStrength: "
        "expected a number of at least 0, got 'x'"
    )
