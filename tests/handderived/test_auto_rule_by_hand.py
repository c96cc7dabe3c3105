"""``detail: auto``'s pieces one by one, against values worked out here: the specular exponent
each model sharpens its error with, the projected radius by trigonometry, the buckets beyond the
table's range, the fallback when no detail is fine enough, and the sagitta of a tessellation."""

from __future__ import annotations

import json
import math
from pathlib import Path
from types import SimpleNamespace

import numpy as np
import pytest

from lighthouse.scene import auto_detail as ad
from lighthouse.scene import resolve, scene_from_text
from lighthouse.scene.model import Material, Shading
from tests.handderived.hand import local

TABLE = json.loads((Path(__file__).resolve().parents[2] / "lighthouse" / "data" / "detail_table.json").read_text())


@pytest.mark.parametrize(
    ("model", "cel_specular", "ks", "expected"),
    [
        ("phong", None, 0.5, 20.0),
        ("blinn-phong", None, 0.5, 80.0),  # b = 4 times alpha
        ("cel", 0.5, 0.5, 80.0),  # cel's specular band is Blinn-Phong's lobe
        ("cel", None, 0.5, 0.0),
        ("gooch", None, 0.5, 0.0),
        ("lambert", None, 0.5, 0.0),
        ("half-lambert", None, 0.5, 0.0),
        ("blinn-phong", None, 0.0, 0.0),  # no specular term at all
        ("phong", None, 0.0, 0.0),
    ],
)
def test_effective_exponent(model, cel_specular, ks, expected):
    shading = Shading(model=model, cel_specular=cel_specular)
    assert ad.effective_exponent(shading, Material(ks=ks, shininess=20)) == expected


def view(position, fov=40.0, projection="perspective", height=4.0):
    return SimpleNamespace(position=np.array(position, float), height=height, camera=SimpleNamespace(fov=fov, projection=projection))


def test_projected_radius_perspective_by_trigonometry():
    """A sphere of radius r (the largest of the matrix's axis lengths) at distance d subtends
    asin(r / d); on screen tan of that over tan(fov / 2), times half the image height."""
    m = local((0, 0, 0), (30, 40, 50), (1.5, 0.5, 1.0))  # rotated: its rows' norms are not its axes'
    got = ad.projected_radius(m, view([0, 0, 6]), (300, 200))
    assert got == pytest.approx(math.tan(math.asin(1.5 / 6)) / math.tan(math.radians(20)) * 100)


def test_projected_radius_orthographic_and_from_inside():
    m = local((0, 0, 0), (0, 0, 0), (2, 2, 2))
    assert ad.projected_radius(m, view([0, 0, 9], projection="orthographic", height=8), (64, 200)) == pytest.approx(2 / 4 * 100)
    # The eye inside the bounding sphere: it fills the view, the radius is as large as it gets.
    assert ad.projected_radius(m, view([0, 0, 1]), (64, 64)) > 1e6


def test_buckets_beyond_the_table_use_its_largest():
    assert ad._bucket(1000, (16, 64, 256)) == 256 and ad._bucket(3000, (0, 32, 128, 512)) == 512
    assert ad._bucket(17, (16, 64, 256)) == 64 and ad._bucket(0, (0, 32, 128, 512)) == 0


def test_a_large_object_uses_the_largest_size_and_says_so():
    choice = ad.choose("icosphere", "fragment", 128, 900.0, 1.0)
    errors = TABLE["entries"]["icosphere"]["fragment"]["128"]["256"]
    assert choice.expected_rmse == errors[str(choice.detail)]
    assert choice.note == "larger than the table's 256 px: its largest size used"
    assert ad.choose("icosphere", "fragment", 128, 100.0, 1.0).note == ""
    assert ad.choose("icosphere", "fragment", 128, 256.0, 1.0).note == ""  # the table's own largest size


def test_no_detail_fine_enough_gives_the_finest_and_says_so():
    choice = ad.choose("sphere", "vertex", 512, 900.0, 1e-4)
    finest = max(int(d) for d in TABLE["entries"]["sphere"]["vertex"]["512"]["256"])
    assert (choice.detail, choice.radius_px, choice.exponent) == (finest, 900.0, 512)
    assert choice.expected_rmse == TABLE["entries"]["sphere"]["vertex"]["512"]["256"][str(finest)]
    assert choice.note == (
        "larger than the table's 256 px: its largest size used; no tessellation reaches 0.0001 steps: the finest in the table"
    )
    assert ad.choose("sphere", "vertex", 512, 50.0, 1e-4).note == "no tessellation reaches 0.0001 steps: the finest in the table"


def test_a_mesh_the_table_does_not_know_keeps_its_default_detail():
    assert ad.choose("cube", "fragment", 0, 50.0, 1.0) is None
    node = resolve(scene_from_text("objects: [{mesh: cube, detail: auto}]")).nodes[0]
    assert node.auto is None and len(node.mesh.positions) > 0


def test_sagitta_of_the_icosahedron_is_one_minus_its_inradius():
    """Icosphere detail 0 is the icosahedron; with circumradius 1 its faces lie
    phi^2 / sqrt(3 (phi^2 + 1)) from the centre."""
    phi = (1 + math.sqrt(5)) / 2
    assert ad.sagitta("icosphere", 0) == pytest.approx(1 - phi**2 / math.sqrt(3 * (phi**2 + 1)), rel=1e-6)  # float32 vertices


def test_the_shipped_table_s_sagitta_is_what_the_code_measures():
    for mesh, by_detail in TABLE["sagitta"].items():
        for d, value in by_detail.items():
            assert ad.sagitta(mesh, int(d)) == pytest.approx(value, rel=1e-5, abs=1e-7), (mesh, d)
