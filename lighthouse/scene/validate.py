"""Checks that span several keys or objects, each error located at the key that must change."""

from __future__ import annotations

import itertools
import math

import msgspec
import numpy as np

from lighthouse import limits
from lighthouse.scene import gbuffer_layouts, shading_models
from lighthouse.scene import lights as light_types
from lighthouse.scene.model import POST_OUTLINES, Scene, shadow_of
from lighthouse.scene.primitives import PRIMITIVES
from lighthouse.scene.source import Source


def _length(v) -> float:
    return float(np.linalg.norm(np.asarray(v, dtype=np.float64)))


def _values(value, path: tuple):
    """(path, value) of every number and string in a model value, depth first (the model's types
    nest a few levels, so the recursion is bounded whatever the YAML was)."""
    if isinstance(value, msgspec.Struct):
        for name in value.__struct_fields__:
            yield from _values(getattr(value, name), path + (name,))
    elif isinstance(value, (tuple, list)):
        for i, item in enumerate(value):
            yield from _values(item, path + (i,))
    elif isinstance(value, dict):
        for key, item in value.items():
            yield from _values(item, path + (key,))
    elif isinstance(value, (float, str)):
        yield path, value


def _check_values(scene: Scene, src: Source) -> None:
    """Every number within float32's finite range and every string usable as a name or a path:
    checked here, at its key, rather than found as an all-black image or a failed open later."""
    for path, value in _values(scene, ()):
        problem = limits.string_problem(value) if isinstance(value, str) else limits.float_problem(value)
        if problem is not None:
            raise src.error(path, problem)
    for i, light in enumerate(scene.lights or ()):
        radiance = np.asarray(light.color, dtype=np.float64) * light.intensity
        if not np.all(np.abs(radiance) <= limits.FLOAT32_MAX):
            raise src.error(
                ("lights", i, "intensity"), "colour times intensity is beyond float32's finite range"
            )
    fov = np.radians(scene.camera.fov) / 2
    if np.tan(fov) == 0 or 1 / np.tan(fov) > limits.FLOAT32_MAX:  # the projection's scale, 1 / tan
        raise src.error(("camera", "fov"), f"{scene.camera.fov:g} is too narrow for float32's range")
    r = scene.render
    if r.samples & (r.samples - 1):
        raise src.error(("render", "samples"), f"{r.samples} is not a power of two (1, 2, 4, 8, ...)")
    problem = limits.render_problem(r.size[0], r.size[1], r.samples, *_frame_extras(scene))
    if problem is not None:
        raise src.error(("render", "size"), problem)


def _frame_extras(scene: Scene) -> tuple[int, str | None]:
    """(geometry-buffer bytes a pixel, the post-process outline's method) of the frame ``scene``
    asks for, for its memory estimate (limits.render_bytes)."""
    post = (
        scene.outline.method if scene.outline is not None and scene.outline.method in POST_OUTLINES else None
    )
    spaces = {scene.shading.space} | {o.shading.space for o in scene.objects}
    if "screen" in spaces:
        return gbuffer_layouts.chosen(scene.render.gbuffer, len(scene.objects)).bytes_per_pixel, post
    return (gbuffer_layouts.TABLE["f32"].normal[0] * 4 if post else 0), post


def _check_area_samples(shading, path: tuple, src: Source) -> None:
    n = shading.area_samples
    if math.isqrt(n) ** 2 != n:
        root = math.isqrt(n)
        raise src.error(
            path + ("area_samples",),
            f"{n} is not a square (an n x n grid): {root * root} or {(root + 1) ** 2}",
        )


def check_scene(scene: Scene, src: Source) -> None:
    _check_values(scene, src)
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
    _check_area_samples(scene.shading, ("shading",), src)
    for i, o in enumerate(scene.objects):
        _check_area_samples(o.shading, ("objects", i, "shading"), src)
    for i, light in enumerate(scene.lights or ()):
        check = light_types.TABLE[light.type].check
        problem = check(light) if check is not None else None
        if problem is not None:
            raise src.error(("lights", i, problem[0]), problem[1])
        if getattr(light, "attenuation", (1,))[0:3] == (0, 0, 0):
            raise src.error(("lights", i, "attenuation"), "must not be all zero")
        if light.parent is not None and light.parent not in names:
            raise src.error(("lights", i, "parent"), _unknown_parent(light.parent, names))
    # What the shaders compute over an area light, in float32: here for a light without a parent
    # (its world light is its own), at resolve for one under a parent's scale.
    lights = scene.lights or ()
    placed = [None if li.parent else light_types.world_light(li, None) for li in lights]
    light_types.check_limits(lights, placed, src)
    _check_shadows(scene, src)
    if cam.parent is not None and cam.parent not in names:
        raise src.error(("camera", "parent"), _unknown_parent(cam.parent, names))
    _check_objects(scene, src, names)
    _check_npr(scene, src)


def _check_npr(scene: Scene, src: Source) -> None:
    """Ramps, outlines: the keys that only make sense together."""
    places = [(("shading",), scene.shading)] + [
        (("objects", i, "shading"), o.shading) for i, o in enumerate(scene.objects)
    ]
    # The first shortest written path under each place's key, found in one pass over the marks
    # (a scan of every mark per object and key was quadratic: 2000 objects took 10 s).
    written_at: dict[tuple, tuple] = {}
    lengths = {len(path) + 1 for path, _ in places}
    for p in src.values:
        for length in lengths:
            q = p[:length]
            if len(p) >= length and (q not in written_at or len(p) < len(written_at[q])):
                written_at[q] = p
    for path, shading in places:
        _check_screen(scene, src, path, shading, written_at)
        if shading.model == "custom" and shading.glsl is None:
            where = written_at.get(path + ("model",)) or path
            raise src.error(
                where,
                "custom shading needs shading.glsl: the GLSL file defining custom_direct and custom_ambient",
            )
        r = shading.ramp
        given = [k for k in ("steps", "stops", "image") if getattr(r, k) is not None]
        if len(given) > 1:
            raise src.error(path + ("ramp",), f"give one of steps, stops or image, not {' and '.join(given)}")
        if r.stops is not None and any(b[0] < a[0] for a, b in itertools.pairwise(r.stops)):
            raise src.error(path + ("ramp", "stops"), "the stops' x values must ascend")
        for key in shading_models.owned_shading_keys():
            # Only keys written here: one inherited from the scene's shading is not this place's error.
            written = written_at.get(path + (key,))
            why = shading_models.refusal(f"shading.{key}", shading.model)
            if written and why is not None and getattr(shading, key) is not None:  # null: none asked
                raise src.error(written, why)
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


def _check_screen(scene: Scene, src: Source, path: tuple, shading, written_at: dict) -> None:
    """Screen space (deferred) lights each pixel once from the geometry buffer: what it cannot do
    is an error where it was asked for, not a silent fallback to another space."""
    if shading.space != "screen":
        return
    if shading.precision == "vertex":
        where = written_at.get(path + ("precision",)) or written_at.get(path + ("space",)) or path
        raise src.error(
            where,
            "per-vertex (Gouraud) shading cannot be lit in screen space: its colour is computed "
            "before rasterising, and screen space lights the pixels afterwards; use precision: "
            "fragment or face, or space: eye",
        )
    if scene.render.samples > 1:
        raise src.error(
            ("render", "samples"),
            "screen-space lighting shades one sample per pixel (a single-sample geometry buffer): "
            "use samples: 1, or space: eye for multisampling",
        )
    layout = gbuffer_layouts.TABLE.get(scene.render.gbuffer)
    if layout is not None and len(scene.objects) > layout.max_objects:
        raise src.error(
            ("render", "gbuffer"),
            f"{layout.name} stores object indices exactly up to {layout.max_objects}, and the "
            f"scene has {len(scene.objects)} objects: use f32 or auto",
        )


def _unknown_parent(name: str, names: dict) -> str:
    import difflib

    hint = difflib.get_close_matches(name, [n for n in names], n=1)
    return f"no object is named '{name}'" + (f" (did you mean '{hint[0]}'?)" if hint else "")


def _views_each() -> str:
    """The views each shadowed light type takes, in words: "a point light takes 6, ..."."""
    each = [
        f"{t.name} {t.shadow.views}" + (" a cascade" if t.shadow.count_field is not None else "")
        for t in light_types.TABLE.values()
        if t.shadow is not None
    ]
    return "views a light takes: " + ", ".join(each)


def _check_shadows(scene: Scene, src: Source) -> None:
    """A PCF kernel is centred on the lookup (odd); the shadow views fit the shader's arrays."""
    views = 0
    for i, light in enumerate(scene.lights or ()):
        shadow = shadow_of(light)
        if shadow is None:
            continue
        if shadow.kernel % 2 == 0:
            raise src.error(("lights", i, "shadow", "kernel"), f"must be odd (centred), got {shadow.kernel}")
        kind = light_types.TABLE[light.type].shadow
        if kind is not None and kind.count_field is None and shadow.cascades not in ("auto", 1):
            raise src.error(
                ("lights", i, "shadow", "cascades"),
                f"a {light.type} light's map has no cascades (directional lights only), "
                f"got {shadow.cascades}",
            )
        views += light_types.shadow_views(light)
        if views > limits.SHADOW_VIEWS:
            raise src.error(
                ("lights", i, "shadow"),
                f"more than {limits.SHADOW_VIEWS} shadow-map views ({_views_each()}): cast fewer shadows",
            )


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
        if obj.parts is not None and (obj.mesh is None or obj.mesh in PRIMITIVES):
            # (an unknown mesh name is the mesh key's error, at resolve)
            what = "the object has no mesh" if obj.mesh is None else f"'{obj.mesh}' is a primitive"
            raise src.error(("objects", i, "parts"), f"parts name a mesh file's parts; {what}", at_key=True)
    # Each object is walked up to a parent already known to be acyclic, once: linear in the objects
    # (a chain of 100 000 parents takes a fraction of a second; tests/hostile/test_limits.py).
    done = [False] * len(scene.objects)
    for i in range(len(scene.objects)):
        chain, on_chain, j = [], {}, i
        while not done[j]:
            if j in on_chain:
                loop = " -> ".join(scene.objects[k].name for k in chain[on_chain[j] :] + [j])
                raise src.error(("objects", i, "parent"), f"parents form a cycle: {limits.cut(loop, 200)}")
            on_chain[j] = len(chain)
            chain.append(j)
            parent = scene.objects[j].parent
            if parent is None:
                break
            j = names[parent]
        for k in chain:
            done[k] = True
