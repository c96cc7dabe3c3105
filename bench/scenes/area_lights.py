"""Area-light specular methods measured: each method's error against the brute-force reference
(lighthouse/exact/area_specular.py) on the cases where the methods fail, and its cost a frame.

The scenes light a floor by one rect light with Phong at ka = kd = 0, ks = 1, so the image is the
specular alone (the diffuse is exact whatever the method: tests/render/test_area_lights.py) and
the error is the method's. bench/area_lights.py charts these; tests/stability/ asserts them.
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
}
SCENE = """
camera: {{position: {camera}, target: [0, 0, 0], fov: 50}}
lights: [{light}]
objects: [{{mesh: plane, detail: 1, scale: {half},
           material: {{color: [1, 1, 1], ka: 0, kd: 0, ks: 1, shininess: {a}}}}}]
shading: {{model: phong, area_method: {method}, area_samples: {samples}}}
render: {{size: [{px}, {px}], background: [0, 0, 0, 0]}}
"""


def scene(case: str, method: str, px: int):
    from lighthouse.scene import resolve, scene_from_text

    camera, light, half, a = CASES[case]
    m, n = METHODS[method]
    text = SCENE.format(camera=camera, light=light, half=half, a=a, method=m, samples=n, px=px)
    return resolve(scene_from_text(text))


def exact(case: str, px: int = 64, cells: int = 192) -> tuple[np.ndarray, np.ndarray]:
    """(H, W, 4) the brute-force specular of the case, and the floor's mask."""
    from lighthouse.exact import area_specular as ras
    from lighthouse.exact.scene import reference_image

    sc = scene(case, "representative", px)
    ref = reference_image(sc)
    m = ref.mask
    P, N = ref.position[m], ref.normal[m]
    V = ras._unit(np.asarray(sc.view.position) - P)
    li = sc.lights[0]
    out = np.zeros(ref.rgba.shape)
    out[m, :3] = (ras.exact("phong", P, N, V, li, CASES[case][3], 4.0, cells) * li.radiance[0])[:, None]
    out[..., 3] = m
    return out, m


def error_steps(
    session, case: str, method: str, expected: np.ndarray, mask: np.ndarray, px: int = 64
) -> float:
    """RMSE in 8-bit steps of the method's render against the exact specular, on the floor."""
    img = session.render(scene(case, method, px))
    both = erode_mask((img[..., 3] > 0) & mask)
    e = img[..., :3][both] - expected[..., :3][both]
    return float(np.sqrt(np.mean(e**2)) * 255.0)


def costs(session, size: int = 512, rounds: int = 5) -> dict[str, float]:
    """Median synced draw time (ms) a frame of the "near" case at size x size per method, and of the
    same floor with no specular (lambert: the exact diffuse alone), interleaved round by round."""
    from lighthouse.scene import resolve, scene_from_text

    scenes = {label: scene("near", label, size) for label in METHODS}
    camera, light, half, a = CASES["near"]
    text = SCENE.format(
        camera=camera, light=light, half=half, a=a, method="representative", samples=16, px=size
    )
    scenes["diffuse only"] = resolve(scene_from_text(text.replace("model: phong", "model: lambert")))
    return interleaved_ms(session, scenes, rounds)
