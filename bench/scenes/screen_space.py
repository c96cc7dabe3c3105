"""Screen space measured: its frame time against forward shading's as lights grow, the geometry
buffer's layouts (bytes, time, error) and the light tiles' size. ``bench/screen_space.py`` runs
these for ``make bench`` and charts them; ``lighthouse bench`` prints the light counts.

Every time is a synced draw (Frame.draw(timing=True): the passes and ctx.finish(), no readback),
the median of interleaved rounds, so drift on a shared machine hits every variant alike.
"""

from __future__ import annotations

import math

import numpy as np

from lighthouse.benchmark.extras import light_scene
from lighthouse.benchmark.measure import interleaved_ms
from lighthouse.exact.scene import reference_image
from lighthouse.metrics import error_stats
from lighthouse.scene import gbuffer_layouts, resolve, scene_from_text

STEP = 1.0 / 255.0


def max_steps(a: np.ndarray, b: np.ndarray) -> float:
    """The largest channel difference in 8-bit steps of the linear values an image shows (clamped
    to [0, 1]: 4096 lights light parts of the floor to 9, where a 1e-4 relative error is 2/255)."""
    return float(np.abs(np.clip(a, 0, 1) - np.clip(b, 0, 1))[..., :3].max() / STEP)


def in_space(text: str, space: str, layout: str | None = None) -> str:
    """``text`` (a scene with ``precision: fragment`` in its shading) lit in ``space``."""
    text = text.replace("precision: fragment", f"precision: fragment, space: {space}", 1)
    if layout is not None:
        text = text.replace("render: {", f"render: {{gbuffer: {layout}, ", 1)
    return text


def crossing(counts, forward_ms, screen_ms) -> float | None:
    """The light count where screen space becomes the faster, interpolated in log-log between the
    two measured counts around it; None where one is faster throughout."""
    d = [math.log(s / f) for f, s in zip(forward_ms, screen_ms, strict=True)]
    for (n0, d0), (n1, d1) in zip(
        zip(counts, d, strict=True), zip(counts[1:], d[1:], strict=True), strict=True
    ):
        if d0 >= 0 > d1:
            t = d0 / (d0 - d1)
            return math.exp(math.log(n0) + t * (math.log(n1) - math.log(n0)))
    return None


def light_counts(session, counts=(1, 4, 16, 64, 256, 1024, 4096), size: int = 512, rounds: int = 3) -> dict:
    """Forward (eye space) against screen space on the issue's scene (point lights of range 0.6
    over a floor and 25 spheres), each count's two images compared."""
    out = {"size": size, "counts": list(counts), "forward_ms": [], "screen_ms": [], "max_steps": []}
    for n in counts:
        text = light_scene(n, size)
        scenes = {
            s: resolve(scene_from_text(in_space(text, s)), session.resources) for s in ("eye", "screen")
        }
        ms = interleaved_ms(session, scenes, rounds)
        images = {s: session.render(sc) for s, sc in scenes.items()}
        out["forward_ms"].append(ms["eye"])
        out["screen_ms"].append(ms["screen"])
        out["max_steps"].append(max_steps(images["eye"], images["screen"]))
    out["crossing"] = crossing(counts, out["forward_ms"], out["screen_ms"])
    return out


# The layouts' error scene: a finely tessellated sphere under all three light types, where the
# normal's and the position's storage show in the specular highlight (as the reference tests).
LAYOUT_SCENE = """
camera: {position: [0.3, 0.4, 3.5], target: [0, 0, 0], fov: 45}
lights:
  - {type: point, position: [2, 2, 3], attenuation: [1, 0.05, 0.01]}
  - {type: directional, direction: [1, -0.5, -1], intensity: 0.4, color: [0.6, 0.8, 1.0]}
  - {type: spot, position: [-2, 1, 2], direction: [2, -1, -2], inner: 10, outer: 20, intensity: 0.7}
objects:
  - {mesh: sphere, detail: 64, material: {color: [0.8, 0.3, 0.2], ka: 0.1, kd: 0.7, ks: 0.5, shininess: 64}}
shading: {model: blinn-phong, precision: fragment}
render: {size: [SIZE, SIZE], background: [0, 0, 0, 0]}
"""


def layouts(session, size: int = 512, rounds: int = 9, lights: int = 16) -> dict:
    """Each geometry-buffer layout: bytes a pixel, draw time (the layout scene, and the light scene
    with ``lights`` lights), largest difference from eye space on both, and RMSE against the exact
    reference."""
    text = LAYOUT_SCENE.replace("SIZE", str(size))
    eye = resolve(scene_from_text(in_space(text, "eye")), session.resources)
    eye_drawn = session.draw(eye, coverage=True)
    ref = reference_image(eye)
    rows = {}
    scenes = {}
    many = {}
    for name in gbuffer_layouts.TABLE:
        scenes[name] = resolve(scene_from_text(in_space(text, "screen", name)), session.resources)
        many[name] = resolve(
            scene_from_text(in_space(light_scene(lights, size), "screen", name)), session.resources
        )
    scenes["eye"], many["eye"] = (
        eye,
        resolve(scene_from_text(in_space(light_scene(lights, size), "eye")), session.resources),
    )
    ms = interleaved_ms(session, scenes, rounds)
    ms_many = interleaved_ms(session, many, rounds)
    eye_many = session.render(many["eye"])
    for name, lay in gbuffer_layouts.TABLE.items():
        drawn = session.draw(scenes[name], coverage=True)
        stats = error_stats(drawn.image, ref.rgba, drawn.coverage > 0, ref.mask)
        rows[name] = {
            "bytes_per_pixel": lay.bytes_per_pixel,
            "draw_ms": ms[name],
            "draw_ms_lights": ms_many[name],
            "max_steps_vs_eye": max_steps(drawn.image, eye_drawn.image),
            # lights 0.15 to 0.65 above the floor: where a position's error shows most
            "max_steps_lights": max_steps(session.render(many[name]), eye_many),
            "rmse_steps": stats.rmse_steps,
            "meaning": lay.meaning,
        }
    eye_stats = error_stats(eye_drawn.image, ref.rgba, eye_drawn.coverage > 0, ref.mask)
    rows["eye (forward)"] = {
        "bytes_per_pixel": 0,
        "draw_ms": ms["eye"],
        "draw_ms_lights": ms_many["eye"],
        "max_steps_vs_eye": 0.0,
        "max_steps_lights": 0.0,
        "rmse_steps": eye_stats.rmse_steps,
        "meaning": "forward shading in eye space, no geometry buffer",
    }
    return {"size": size, "lights": lights, "layouts": rows, "shipped": gbuffer_layouts.SHIPPED}


def tile_sizes(session, sizes=(8, 16, 32, 64), count: int = 1024, size: int = 512, rounds: int = 3) -> dict:
    """The light tiles' side against the frame time at ``count`` lights (the aim scene)."""
    scene = resolve(scene_from_text(in_space(light_scene(count, size), "screen")), session.resources)
    lighting = session.frame.named["lighting"]
    kept = lighting.tile_size
    out = {}
    try:
        for t in sizes:
            lighting.tile_size = t
            lighting.forget()  # the lists are planned per scene
            out[str(t)] = interleaved_ms(session, {"s": scene}, rounds)["s"]
    finally:
        lighting.tile_size = kept
        lighting.forget()
    return {"count": count, "size": size, "draw_ms": out}
