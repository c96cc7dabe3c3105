"""Area-light specular methods measured: each method's error against the brute-force reference
(lighthouse/exact/area_specular.py) on the cases where the methods fail, and its cost a frame.

The scenes light a floor by one rect light at ka = kd = 0, ks = 1 (Phong, Blinn-Phong) or as a
white metal (physical: f0 = 1), so the image is the specular alone (the diffuse is exact whatever
the method: tests/render/test_area_lights.py) and the error is the method's. A case's shininess a
is the Phong family's; physical takes the roughness of a GGX lobe as wide, alpha = sqrt(2 / (a + 2))
(scene/shading_models.py's relation read backwards). bench/area_lights.py charts these;
tests/stability/ asserts them.
"""

from __future__ import annotations

import numpy as np

from lighthouse.benchmark.measure import interleaved_ms
from lighthouse.metrics import erode_mask

# name: (camera position, light, floor half-size, shininess), each a way the methods fail.
CASES: dict[str, tuple[str, str, float, float]] = {
    "near": (
        "[0, 3, 3.5]",
        "{type: rect, position: [0, 0.6, 0], direction: [0, -1, 0.3], up: [0, 0, -1], size: [1.2, 0.8]}",
        2.0,
        16.0,
    ),
    "large-close": (
        "[0, 3, 3.5]",
        "{type: rect, position: [0, 0.25, 0], direction: [0, -1, 0], up: [0, 0, -1], size: [3, 3]}",
        2.0,
        16.0,
    ),
    "high-shininess": (  # intensity 16: the lobe's solid angle 2 pi / 257 would leave a peak of 0.02
        "[0, 3, 3.5]",
        "{type: rect, position: [0, 0.6, 0], direction: [0, -1, 0.3], up: [0, 0, -1], size: [1.2, 0.8], "
        "intensity: 16}",
        2.0,
        256.0,
    ),
    "grazing": (
        "[0, 0.35, 4]",
        "{type: rect, position: [0, 0.6, -1.5], direction: [0, -0.3, 1], up: [0, 1, 0], size: [1.2, 0.8]}",
        3.0,
        16.0,
    ),
}
METHODS: dict[str, tuple[str, int]] = {  # label: (area_method, area_samples)
    "representative": ("representative", 16),
    "sampled-4": ("sampled", 4),
    "sampled-16": ("sampled", 16),
    "sampled-64": ("sampled", 64),
    "ltc": ("ltc", 16),
}
MODELS = ("phong", "blinn-phong", "physical")
# The methods each model has: physical's representative and sampled are the Phong family's alone, so
# there the "representative" render is its default (the light along its vector irradiance).
MODEL_METHODS = {
    "phong": tuple(METHODS),
    "blinn-phong": tuple(METHODS),
    "physical": ("representative", "ltc"),
}


def roughness(a: float) -> float:
    """physical's roughness whose GGX lobe is as wide as (R.L)^a: alpha = sqrt(2 / (a + 2))."""
    return (2.0 / (a + 2.0)) ** 0.25


SCENE = """
camera: {{position: {camera}, target: [0, 0, 0], fov: 50}}
lights: [{light}]
objects: [{{mesh: plane, detail: 1, scale: {half},
           material: {{color: [1, 1, 1], ka: 0, kd: 0, ks: 1, shininess: {a}, metallic: 1, roughness: {r}}}}}]
shading: {{model: {model}, area_method: {method}, area_samples: {samples}}}
render: {{size: [{px}, {px}], background: [0, 0, 0, 0]}}
"""


def text(case: str, method: str, px: int, model: str = "phong") -> str:
    camera, light, half, a = CASES[case]
    m, n = METHODS[method]
    return SCENE.format(
        camera=camera, light=light, half=half, a=a, r=roughness(a), method=m, samples=n, px=px, model=model
    )


def scene(case: str, method: str, px: int, model: str = "phong"):
    from lighthouse.scene import resolve, scene_from_text

    return resolve(scene_from_text(text(case, method, px, model)))


def exact(case: str, px: int = 64, cells: int = 192, model: str = "phong") -> tuple[np.ndarray, np.ndarray]:
    """(H, W, 4) the brute-force specular of the case, and the floor's mask."""
    from lighthouse.exact import area_specular as ras
    from lighthouse.exact.scene import reference_image

    sc = scene(case, "representative", px, model)
    ref = reference_image(sc)
    m = ref.mask
    P, N = ref.position[m], ref.normal[m]
    V = ras._unit(np.asarray(sc.view.position) - P)
    li = sc.lights[0]
    out = np.zeros(ref.rgba.shape)
    a = CASES[case][3]
    if model == "physical":  # white metal: f0 = 1, so F = 1 and the specular is the first integral
        spec = ras.exact_physical(P, N, V, li, roughness(a), cells)[:, 0]
    else:
        spec = ras.exact(model, P, N, V, li, a, 4.0, cells)
    out[m, :3] = (spec * li.radiance[0])[:, None]
    out[..., 3] = m
    return out, m


def error_steps(
    session,
    case: str,
    method: str,
    expected: np.ndarray,
    mask: np.ndarray,
    px: int = 64,
    model: str = "phong",
) -> float:
    """RMSE in 8-bit steps of the method's render against the exact specular, on the floor."""
    img = session.render(scene(case, method, px, model))
    both = erode_mask((img[..., 3] > 0) & mask)
    e = img[..., :3][both] - expected[..., :3][both]
    return float(np.sqrt(np.mean(e**2)) * 255.0)


POINT = "{type: point, position: [0, 0.6, 0]}"


def costs(session, size: int = 512, rounds: int = 5) -> dict[str, float]:
    """Median synced draw time (ms) a frame of the "near" case at size x size per model and method
    ("model method"), of the same floor with no specular (lambert: the exact diffuse alone), and of
    each model under one unshadowed point light at the rect's centre (the ratios' baseline),
    interleaved round by round."""
    from lighthouse.scene import resolve, scene_from_text

    scenes = {f"{model} {m}": scene("near", m, size, model) for model in MODELS for m in MODEL_METHODS[model]}
    near = text("near", "representative", size)
    scenes["diffuse only"] = resolve(scene_from_text(near.replace("model: phong", "model: lambert")))
    for model in MODELS:
        point = near.replace(CASES["near"][1], POINT).replace("model: phong", f"model: {model}")
        scenes[f"{model} point light"] = resolve(scene_from_text(point))
    return interleaved_ms(session, scenes, rounds)
