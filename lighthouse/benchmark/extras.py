"""Timings on one scene, in one run: the cel ramp texture against the lecture's if/else branches
(is branching slow?), and each outline method against none."""

from __future__ import annotations

import math
import statistics

from lighthouse.benchmark.measure import Measurer

SCENE = """
camera: {{position: [0, 0, 3.5]}}
lights: [{{type: directional, direction: [-1, -1, -1]}}]
objects: [{{mesh: icosphere, detail: 4, material: {{color: [0.8, 0.3, 0.2], ks: 0.5, shininess: 24}}}}]
shading: {{model: cel, cel_method: {method}, ramp: {ramp}}}
outline: {outline}
render: {{size: [{size}, {size}]}}
"""
ROUNDS = 3  # configurations measured in turn, so that drift on a shared machine hits all alike


def _interleaved(measurer: Measurer, texts: dict[str, str]) -> dict[str, float]:
    runs: dict[str, list[float]] = {k: [] for k in texts}
    for _ in range(ROUNDS):
        for k, t in texts.items():
            runs[k].append(measurer.measure_text(t, None).draw_ms)
    return {k: statistics.median(v) for k, v in runs.items()}


def cel_methods(measurer: Measurer, size: int = 512) -> dict:
    texts = {}
    for name, ramp in (("4 steps", "{steps: 4}"), ("16 steps", "{steps: 16}")):
        for method in ("ramp", "branches"):
            texts[f"{method}, {name}"] = SCENE.format(method=method, ramp=ramp, outline="null", size=size)
    return {"size": size, "draw_ms": _interleaved(measurer, texts)}


def outline_methods(measurer: Measurer, size: int = 512) -> dict:
    outlines = {
        "none": "null",
        "hull": "{method: hull, width: 3}",
        "wireframe": "{method: wireframe, width: 2}",
        "sobel": "{method: sobel, width: 2}",
        "canny": "{method: canny}",
    }
    texts = {
        k: SCENE.format(method="ramp", ramp="{steps: 4}", outline=o, size=size) for k, o in outlines.items()
    }
    return {"size": size, "draw_ms": _interleaved(measurer, texts)}


AUTO_SCENES = {
    "reference sphere": """
camera: {position: [0, 0, 3.5]}
lights: [{type: point, position: [2, 2, 3]}]
objects: [{mesh: icosphere, detail: DETAIL, material: {color: [0.8, 0.3, 0.2], ks: 0.5, shininess: 32}}]
shading: {model: blinn-phong, precision: fragment}
render: {size: [512, 512], background: [0, 0, 0, 0]}
""",
    "five spheres, near to far": """
camera: {position: [0, 0.5, 6], target: [0, 0, -6], fov: 45}
lights: [{type: point, position: [3, 4, 5]}]
objects:
  - {mesh: icosphere, detail: DETAIL, translate: [-2.2, 0, 0], material: {color: [0.8, 0.3, 0.2]}}
  - {mesh: icosphere, detail: DETAIL, translate: [0, 0, -3], material: {color: [0.3, 0.8, 0.2]}}
  - {mesh: icosphere, detail: DETAIL, translate: [2.5, 0, -6], material: {color: [0.2, 0.3, 0.8]}}
  - {mesh: icosphere, detail: DETAIL, translate: [-4, 0.5, -12], material: {color: [0.8, 0.8, 0.2]}}
  - {mesh: icosphere, detail: DETAIL, translate: [5, 1, -20], material: {color: [0.8, 0.2, 0.8]}}
shading: {model: blinn-phong, precision: fragment}
render: {size: [512, 512], background: [0, 0, 0, 0]}
""",
}
FIXED_HIGH = 7  # 327 680 triangles a sphere


def auto_detail(measurer: Measurer) -> dict:
    """detail: auto against a fixed high tessellation: speed-up, and the error each has."""
    from lighthouse.exact.scene import reference_image
    from lighthouse.metrics import error_stats
    from lighthouse.scene import resolve, scene_from_text

    out = {}
    session = measurer.session
    for name, text in AUTO_SCENES.items():
        scenes = {
            k: resolve(scene_from_text(text.replace("DETAIL", d)), session.resources)
            for k, d in (("auto", "auto"), ("fixed", str(FIXED_HIGH)))
        }
        times: dict[str, list[float]] = {"auto": [], "fixed": []}
        for _ in range(ROUNDS):
            for k, sc in scenes.items():
                times[k].append(measurer.measure(sc).draw_ms)
        ref = reference_image(scenes["auto"])
        images = {}
        for k, sc in scenes.items():
            drawn = session.draw(sc, coverage=True)
            images[k] = (drawn.image, drawn.coverage > 0)
        err = {
            k: error_stats(img, ref.rgba, cov, ref.mask, expected_objects=ref.object_index).rmse_steps
            for k, (img, cov) in images.items()
        }
        between = error_stats(
            images["auto"][0],
            images["fixed"][0],
            images["auto"][1],
            images["fixed"][1],
            expected_objects=ref.object_index,
        )
        auto_ms, fixed_ms = statistics.median(times["auto"]), statistics.median(times["fixed"])
        out[name] = {
            "auto_ms": auto_ms,
            "fixed_ms": fixed_ms,
            "speedup": fixed_ms / auto_ms,
            "auto_triangles": sum(n.mesh.triangles for n in scenes["auto"].nodes),
            "fixed_triangles": sum(n.mesh.triangles for n in scenes["fixed"].nodes),
            "auto_details": [n.auto.detail if n.auto else None for n in scenes["auto"].nodes],
            "auto_rmse_steps": err["auto"],
            "fixed_rmse_steps": err["fixed"],
            "auto_vs_fixed_max_steps": between.max_steps,
            "auto_vs_fixed_rmse_steps": between.rmse_steps,
        }
    return out


LIGHT_COUNTS = (1, 16, 64, 256, 1024, 4096)


def light_scene(count: int, size: int = 512) -> str:
    """The issue's scene: ``count`` point lights of range 0.6 over a floor and 25 spheres, the lights
    on a golden-angle spiral (deterministic, spread evenly), their total power constant."""
    golden = 2.399963229728653  # pi (3 - sqrt 5)
    lights = []
    for i in range(count):
        r, a = 4.5 * ((i + 0.5) / count) ** 0.5, i * golden
        x, z, y = r * math.cos(a), r * math.sin(a), 0.15 + 0.5 * ((i * 0.618034) % 1.0)
        lights.append(f"{{type: point, position: [{x:.4f}, {y:.4f}, {z:.4f}], intensity: 2, range: 0.6}}")
    spheres = "\n".join(
        f"  - {{mesh: icosphere, detail: 3, scale: 0.35, translate: [{1.6 * i - 3.2:.1f}, 0.35, {z:.1f}]}}"
        for i in range(5)
        for z in (-3.2, -1.6, 0.0, 1.6, 3.2)
    )
    return f"""
camera: {{position: [0, 6, 7.5], target: [0, 0, 0]}}
lights: [{", ".join(lights)}]
objects:
  - {{mesh: plane, scale: 5, material: {{color: [0.7, 0.7, 0.7]}}}}
{spheres}
shading: {{model: blinn-phong, precision: fragment}}
render: {{size: [{size}, {size}]}}
"""


def light_counts(measurer: Measurer, size: int = 512, counts: tuple[int, ...] = LIGHT_COUNTS) -> dict:
    """Frame time against the number of point lights, forward (the light texture, every light at
    every fragment) and screen space (the lights listed for the pixel's tile). At most 3 timed
    frames each: 4096 lights take seconds a frame forward on llvmpipe, and the spread is small."""
    text = lambda n, space: light_scene(n, size).replace(  # noqa: E731
        "precision: fragment", f"precision: fragment, space: {space}"
    )
    few = Measurer(measurer.session, min(measurer.frames, 3))
    forward = _interleaved(few, {str(n): text(n, "eye") for n in counts})
    screen = _interleaved(few, {str(n): text(n, "screen") for n in counts})
    return {"size": size, "draw_ms": forward, "screen_draw_ms": screen}


def light_counts_line(result: dict) -> str:
    forward = ", ".join(f"{k} {v:.1f} ms" for k, v in result["draw_ms"].items())
    screen = ", ".join(f"{k} {v:.1f} ms" for k, v in result["screen_draw_ms"].items())
    return f"lights: forward {forward}; screen space {screen}"
