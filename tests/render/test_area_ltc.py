"""shading.area_method: ltc, the linearly transformed cosines (Heitz et al. 2016) of
glsl/lib/area_specular.glsl with the tables scripts/ltc/fit.py fitted (lighthouse/data/ltc.npz):
in GL against the reference's own NumPy evaluation of the same method (its own lookup, frame and
clipped polygon integral: lighthouse/exact/area_specular.py ltc), and the method against the
brute-force quadrature of the exact specular over the emitter (the issue's figures: within 2/255
RMSE and the reflected energy within 3%). The table's own fit error is checked by quadrature over
the sphere. Measured figures are in each test and in docs/area-lights.md."""

from __future__ import annotations

import math
import sys
from pathlib import Path

import numpy as np
import pytest

from lighthouse.exact import area_specular as ras
from lighthouse.exact.scene import reference_image
from lighthouse.frame.forward import LTC_UNIT
from lighthouse.frame.shadows import SHADOW_UNIT
from lighthouse.frame.user_uniforms import USER_UNIT
from lighthouse.scene import resolve, scene_from_text
from lighthouse.shaders import ltc
from lighthouse.shaders.features import program_features
from tests.helpers import STEP, assert_close, covered

ROOT = Path(__file__).resolve().parents[2]

SCENE = """
camera: {{position: [0, 3, 3.5], target: [0, 0, 0], fov: 50}}
lights: [{light}]
objects: [{{mesh: plane, detail: 1, scale: 2, material: {{color: [0.9, 0.7, 0.5], ka: 0, kd: 0, ks: 1,
           shininess: {a}, metallic: 1, roughness: {r}}}}}]
shading: {{model: {model}, area_method: {method}, space: {space}}}
render: {{size: [{px}, {px}], background: [0, 0, 0, 0]}}
"""
# A rect light tilted near the floor (the area-light table's "near" case) and a disk beside it.
LIGHTS = {
    "rect": "{type: rect, position: [0, 0.6, 0], direction: [0, -1, 0.3], up: [0, 0, -1], size: [1.2, 0.8]}",
    "disk": "{type: disk, position: [0.2, 0.7, -0.3], direction: [0, -1, 0.4], up: [0, 0, -1], radius: 0.5}",
}


def case(model, light, a=16.0, r=0.35, method="ltc", space="world", px=64):
    text = SCENE.format(light=LIGHTS[light], model=model, a=a, r=r, method=method, space=space, px=px)
    return resolve(scene_from_text(text))


def points(sc):
    ref = reference_image(sc)
    m = ref.mask
    P, N = ref.position[m], ref.normal[m]
    return ref, m, P, N, ras._unit(np.asarray(sc.view.position) - P)


def exact_specular(sc, model, a, r, cells=96):
    """(H, W, 4): the specular by brute-force quadrature over the light, on the reference's points
    (the floor's ka = kd = 0: the image is the specular alone); 96 cells a side are within 0.001
    step RMSE of 256 (measured on the rect under phong and the disk under physical)."""
    ref, m, P, N, V = points(sc)
    li = sc.lights[0]
    if model == "physical":
        ab = ras.exact_physical(P, N, V, li, r, n=cells)
        spec = np.asarray([0.9, 0.7, 0.5]) * (ab[:, :1] - ab[:, 1:]) + ab[:, 1:]  # metallic: f0 = colour
    else:
        spec = np.repeat(ras.exact(model, P, N, V, li, a, 4.0, n=cells)[:, None], 3, axis=1)
    out = np.zeros(ref.rgba.shape)
    out[m, :3] = spec * li.radiance
    out[..., 3] = m
    return out, m


@pytest.mark.parametrize("model", ["phong", "blinn-phong", "physical"])
@pytest.mark.parametrize("light", ["rect", "disk"])
def test_ltc_in_gl_is_the_references_ltc(session, model, light):
    """The GL and the reference's NumPy evaluation of the same method and table: measured at most
    0.0001 steps RMSE on the rect and 0.0003 on the disk (the GL's 32-gon of the disk's area
    against the reference's 512-gon on its circle), 0.004 steps at the worst pixel."""
    sc = case(model, light)
    img, ref = session.render(sc), reference_image(sc)
    assert ref.rgba[..., :3].max() > 0.05
    rmse = 0.002 * STEP if light == "rect" else 0.005 * STEP
    assert_close(f"ltc-{model}-{light}", img, ref.rgba, covered(img, ref.mask), rmse=rmse, frac=0.002)


def test_ltc_in_screen_space_is_the_references_ltc(session):
    """The screen-space lighting pass binds the same table: measured 0.010 steps RMSE (the geometry
    buffer's stored normal and depth)."""
    sc = case("physical", "rect", space="screen")
    img, ref = session.render(sc), reference_image(sc)
    assert_close("ltc-screen", img, ref.rgba, covered(img, ref.mask), rmse=0.03 * STEP, frac=0.002)


# (model, shininess, roughness): the metal floor at roughness 0.35 and 0.6 and the lecture's
# two lobes at shininess 16 and 64 (blinn's exponent 4 a), each with its measured RMSE (8-bit steps)
# and reflected energy against the quadrature at 48x48, rect then disk.
AGAINST_EXACT = {
    ("physical", 16.0, 0.35): "0.77 steps, -2.2%; 0.58, -1.8%",
    ("physical", 16.0, 0.6): "1.23, -0.03%; 1.00, +0.7%",
    ("blinn-phong", 16.0, 0.5): "1.35, -1.5%; 1.21, -1.5%",
    ("blinn-phong", 64.0, 0.5): "0.35, -0.01%; 0.32, +0.09%",
    ("phong", 16.0, 0.5): "1.81, -0.85%; 1.56, -0.78%",
}


@pytest.mark.parametrize("model, a, r", list(AGAINST_EXACT))
@pytest.mark.parametrize("light", ["rect", "disk"])
def test_ltc_is_within_two_steps_of_the_exact_specular(session, model, a, r, light):
    """The issue's bounds: 2/255 RMSE and the energy within 3% (AGAINST_EXACT's figures). Before
    the amplitudes were renormalised to the LTC's mass above the horizon every case lost 3 to 4%."""
    sc = case(model, light, a=a, r=r, px=48)
    img = session.render(sc)
    want, m = exact_specular(sc, model, a, r)
    mask = covered(img, m)
    diff = img[..., :3][mask] - want[..., :3][mask]
    rmse = float(np.sqrt(np.mean(diff**2)) / STEP)
    energy = float(img[..., :3][mask].sum() / want[..., :3][mask].sum() - 1.0)
    print(f"{model} a={a} r={r} {light}: {rmse:.3f} steps, energy {energy:+.4f}")
    assert want[..., :3].max() > 0.05
    assert rmse <= 2.0
    assert abs(energy) <= 0.03


def test_the_representative_point_fails_where_ltc_holds(session):
    """The control: on the same near rect, Karis's representative point is 20 steps off for Phong
    (docs/area-lights.md's table), so the quadrature here can tell a method that fails."""
    sc = case("phong", "rect", a=16.0, method="representative")
    img = session.render(sc)
    want, m = exact_specular(sc, "phong", 16.0, 0.5)
    mask = covered(img, m)
    rmse = float(np.sqrt(np.mean((img[..., :3][mask] - want[..., :3][mask]) ** 2)) / STEP)
    assert rmse > 10.0


def _sphere_l1(kind: str, i: int, j: int, n: int = 400) -> float:
    """The L1 distance between the stored cell's LTC and its lobe over the sphere, by a plain
    (theta, phi) quadrature (not the fit's importance sampling)."""
    sys.path.insert(0, str(ROOT / "scripts" / "ltc"))
    import fit  # the lobes as the fit defines them

    t = ltc._tables()
    m = t[f"{kind}_matrix"][i, j].astype(np.float64)
    r = float(t[f"{kind}_r"][i])
    cos_v = max(1.0 - float(t[f"{kind}_t"][j]) ** 2, fit.COS_MIN)
    V = np.array([math.sqrt(1 - cos_v * cos_v), 0.0, cos_v])
    theta = (np.arange(n) + 0.5) / n * math.pi
    phi = (np.arange(2 * n) + 0.5) / (2 * n) * 2 * math.pi
    th, ph = np.meshgrid(theta, phi, indexing="ij")
    L = np.stack([np.sin(th) * np.cos(ph), np.sin(th) * np.sin(ph), np.cos(th)], -1).reshape(-1, 3)
    dw = (np.sin(th) * (math.pi / n) * (math.pi / n)).reshape(-1)
    f = fit.lobe(kind, r, V, L)[0]
    norm = float(np.sum(f * dw))
    inv = np.array([[m[0], 0.0, m[1]], [0.0, 1.0, 0.0], [m[2], 0.0, m[3]]])
    d = fit.ltc_eval(inv, L)
    return float(np.sum(np.abs(d - f / norm) * dw)), norm, inv


@pytest.mark.parametrize(
    "kind, i, j", [("ggx", 10, 12), ("ggx", 19, 25), ("blinn", 12, 8), ("phong", 14, 20)]
)
def test_the_table_holds_the_fit_it_states(kind, i, j):
    """A stored cell's LTC against its lobe by a plain (theta, phi) quadrature over the sphere
    (not the fit's, and at other nodes): its L1 distance is the one the table states (measured
    equal to 4 decimals; 0.005 allowed) and its amplitude the lobe's integral over the LTC's mass
    above the horizon (within 0.5%). The table's medians: ggx 0.062, blinn 0.31, phong 0.36; these
    cells 0.077 (ggx, r 0.34), 0.35 (ggx, r 0.63 at 69 degrees), 0.30 (blinn), 0.34 (phong): a
    clamped cosine through a matrix has heavier tails than (R.L)^e, which is why the Phong family's
    figures against the quadrature are measured above rather than assumed."""
    sys.path.insert(0, str(ROOT / "scripts" / "ltc"))
    import fit  # the lobes and the mass above the horizon, as the fit defines them

    l1, norm, inv = _sphere_l1(kind, i, j)
    t = ltc._tables()
    assert l1 == pytest.approx(float(t[f"{kind}_error"][i, j]), abs=0.005)
    stored = float(t[f"{kind}_amplitude"][i, j, 0]) * fit.mass_above(inv)
    assert norm == pytest.approx(stored, rel=0.005)


def test_ltc_reaches_the_lobes_it_serves():
    def defines(model, method="ltc"):
        sc = case(model, "rect", method=method)
        return program_features(sc, sc.nodes[0]).defines()

    for model in ("phong", "blinn-phong", "physical"):
        d = defines(model)
        assert "AREA_SPECULAR_LTC" in d and d["LTC_SIZE"] == str(ltc.size())
    assert not any(k.startswith(("AREA_", "LTC_")) for k in defines("lambert"))
    # The Phong family's methods do not reach physical: it keeps the light along its vector irradiance.
    assert not any(k.startswith("AREA_") for k in defines("physical", "representative"))


def test_the_tables_unit_is_its_own():
    """The table's sampler unit is neither the shadow atlas's nor any of the user's samplers'."""
    assert SHADOW_UNIT < LTC_UNIT < USER_UNIT


def test_watch_keeps_a_drawn_scenes_table_and_releases_it_after(session):
    """Frame.retain (watch, after each frame) keeps the table a kept scene's plans draw with, and
    releases it once no kept scene reads it (a watch run must not grow; a plan must not draw with
    a released texture)."""
    frame = session.frame
    sc = case("physical", "rect")
    first = session.render(sc)
    frame.retain(sc)
    assert ("ltc", "ggx") in frame.textures._textures
    np.testing.assert_array_equal(session.render(sc), first)
    frame.retain(case("physical", "rect", method="representative"))  # no table read
    assert not any(k[0] == "ltc" for k in frame.textures._textures)
