"""Checks that span several keys or objects, each error located at the key that must change."""

from __future__ import annotations

import itertools

import numpy as np

from lighthouse.scene import shading_models
from lighthouse.scene.model import POST_OUTLINES, DirectionalLight, Scene, SpotLight
from lighthouse.scene.source import Source


def _length(v) -> float:
    return float(np.linalg.norm(np.asarray(v, dtype=np.float64)))


def check_scene(scene: Scene, src: Source) -> None:
    cam = scene.camera
    if cam.near is not None and cam.far is not None and cam.near >= cam.far:
        raise src.error(("camera", "far"), f"far ({cam.far:g}) must be greater than near ({cam.near:g})")
    if _length(cam.up) == 0:
        raise src.error(("camera", "up"), "must not be zero-length")
    if cam.position is not None and cam.target is not None:
        view = np.subtract(cam.target, cam.position)
        if _length(view) == 0:
            raise src.error(("camera", "target"), "must differ from camera.position")
        if _length(np.cross(view, cam.up)) <= 1e-9 * _length(view) * _length(cam.up):
            raise src.error(("camera", "up"), "must not be parallel to the view direction")
    names = {o.name: i for i, o in enumerate(scene.objects) if o.name is not None}
    for i, light in enumerate(scene.lights or ()):
        if isinstance(light, (DirectionalLight, SpotLight)) and _length(light.direction) == 0:
            raise src.error(("lights", i, "direction"), "must not be zero-length")
        if isinstance(light, SpotLight) and light.inner > light.outer:
            raise src.error(
                ("lights", i, "inner"), f"inner ({light.inner:g}) must not exceed outer ({light.outer:g})"
            )
        if getattr(light, "attenuation", (1,))[0:3] == (0, 0, 0):
            raise src.error(("lights", i, "attenuation"), "must not be all zero")
        if light.parent is not None and light.parent not in names:
            raise src.error(("lights", i, "parent"), _unknown_parent(light.parent, names))
    if cam.parent is not None and cam.parent not in names:
        raise src.error(("camera", "parent"), _unknown_parent(cam.parent, names))
    _check_objects(scene, src, names)
    _check_npr(scene, src)


def _check_npr(scene: Scene, src: Source) -> None:
    """Ramps, outlines: the keys that only make sense together."""
    places = [(("shading",), scene.shading)] + [
        (("objects", i, "shading"), o.shading) for i, o in enumerate(scene.objects)
    ]
    for path, shading in places:
        r = shading.ramp
        given = [k for k in ("steps", "stops", "image") if getattr(r, k) is not None]
        if len(given) > 1:
            raise src.error(path + ("ramp",), f"give one of steps, stops or image, not {' and '.join(given)}")
        if r.stops is not None and any(b[0] < a[0] for a, b in itertools.pairwise(r.stops)):
            raise src.error(path + ("ramp", "stops"), "the stops' x values must ascend")
        for key in shading_models.owned_shading_keys():
            # Only keys written here: one inherited from the scene's shading is not this place's error.
            written = [p for p in src.values if p[: len(path) + 1] == path + (key,)]
            why = shading_models.refusal(f"shading.{key}", shading.model)
            if written and why is not None and getattr(shading, key) is not None:  # null: none asked
                raise src.error(min(written, key=len), why)
    o = scene.outline
    if o is not None and o.method == "canny" and o.low > o.high:
        raise src.error(("outline", "low"), f"low ({o.low:g}) must not exceed high ({o.high:g})")
    if o is not None and o.method in POST_OUTLINES and scene.render.samples > 1:
        raise src.error(
            ("render", "samples"), f"{o.method} outlines work on single-sample buffers: use samples: 1"
        )
    for i, obj in enumerate(scene.objects):
        if obj.outline is not None and obj.outline.method in POST_OUTLINES:
            raise src.error(
                ("objects", i, "outline", "method"),
                f"{obj.outline.method} is a post-process of the whole frame: set it in the scene's outline",
            )


def _unknown_parent(name: str, names: dict) -> str:
    import difflib

    hint = difflib.get_close_matches(name, [n for n in names], n=1)
    return f"no object is named '{name}'" + (f" (did you mean '{hint[0]}'?)" if hint else "")


def _check_objects(scene: Scene, src: Source, names: dict) -> None:
    seen: dict[str, int] = {}
    for i, obj in enumerate(scene.objects):
        if obj.name is not None:
            if obj.name in seen:
                raise src.error(
                    ("objects", i, "name"), f"duplicate name '{obj.name}' (also objects[{seen[obj.name]}])"
                )
            seen[obj.name] = i
        scale = obj.scale if isinstance(obj.scale, tuple) else (obj.scale,)
        if any(s <= 0 for s in scale):
            shown = ", ".join(f"{v:g}" for v in scale)
            shown = f"[{shown}]" if isinstance(obj.scale, tuple) else shown
            raise src.error(("objects", i, "scale"), f"every scale must be > 0, got {shown}")
        if obj.parent is not None and obj.parent not in names:
            raise src.error(("objects", i, "parent"), _unknown_parent(obj.parent, names))
    for i in range(len(scene.objects)):
        chain, j = [i], i
        while scene.objects[j].parent is not None:
            j = names[scene.objects[j].parent]
            if j in chain:
                loop = " -> ".join(scene.objects[k].name for k in chain[chain.index(j) :] + [j])
                raise src.error(("objects", i, "parent"), f"parents form a cycle: {loop}")
            chain.append(j)
