"""The ``uniforms:`` mappings' shapes, checked on the plain data before typed conversion (msgspec's
error for a mapping's value names no key): each name a GLSL identifier that is not a built-in,
each value a number, true/false, a list of 2 to 4 numbers or an image path. Whether the value suits
the uniform's GLSL type is known only from the program (lighthouse/frame/user_uniforms.py)."""

from __future__ import annotations

import re
from dataclasses import dataclass
from typing import Any

from lighthouse.limits import cut
from lighthouse.scene.source import Source

# Set by lighthouse for every program that runs user GLSL (glsl/lib/common.glsl): never a scene's.
BUILTINS: dict[str, str] = {
    "u_time": "float: the scene's time, seconds",
    "u_frame": "int: the frame number",
    "u_resolution": "vec2: the image's size, pixels",
    "u_camera_position": "vec3: the camera's position, world space",
}
_IDENTIFIER = re.compile(r"[A-Za-z_][A-Za-z0-9_]*")
SHAPES = "a number, true or false, a list of 2 to 4 numbers, or an image path"


def _number(v: Any) -> bool:
    return isinstance(v, (int, float)) and not isinstance(v, bool)


def value_problem(value: Any) -> str | None:
    """Why ``value`` is no uniform value, or None."""
    if isinstance(value, (bool, str)) or _number(value):
        return None
    if isinstance(value, list):
        if not 2 <= len(value) <= 4:
            n = len(value)
            return f"a list of {n} value{'s' if n != 1 else ''}: a vector has 2 to 4 (vec2 to vec4)"
        if not all(_number(v) for v in value):
            return "a vector's components must be numbers"
        return None
    shown = "a mapping" if isinstance(value, dict) else "null" if value is None else cut(repr(value))
    return f"expected {SHAPES}, got {shown}"


def check_uniform_data(data: dict, src: Source) -> None:
    objects = data.get("objects")
    places = [(("uniforms",), data.get("uniforms"))]
    places += [
        (("objects", i, "uniforms"), o.get("uniforms"))
        for i, o in enumerate(objects if isinstance(objects, list) else ())
        if isinstance(o, dict)
    ]
    for path, mapping in places:
        if mapping is None:
            continue
        if not isinstance(mapping, dict):
            raise src.error(path, "expected a mapping of uniform names to values, e.g. {u_tint: [1, 0, 0]}")
        for name, value in mapping.items():
            where = path + (name,)
            if not isinstance(name, str) or not _IDENTIFIER.fullmatch(name) or name.startswith("gl_"):
                raise src.error(where, f"{cut(repr(name))} is not a GLSL uniform name", at_key=True)
            if name in BUILTINS:
                raise src.error(
                    where, f"{name} is a built-in ({BUILTINS[name]}): lighthouse sets it", at_key=True
                )
            problem = value_problem(value)
            if problem is not None:
                raise src.error(where, problem)


@dataclass(frozen=True, eq=False)
class GivenUniform:
    """One uniform a scene gives an object: the value as written, where it was written (the key an
    error about it names) and, for an image path, the image (read at resolve, so watch sees it)."""

    name: str
    value: bool | int | float | tuple[float, ...] | str
    where: tuple  # ("uniforms", name) or ("objects", i, "uniforms", name)
    image: Any = None  # (H, W, 4) uint8 sRGB, row 0 at the top, for a string


def given_uniforms(file, i: int | None, res) -> tuple[GivenUniform, ...]:
    """The scene's uniforms (``i`` None) or object ``i``'s, the object's own over the scene's."""
    from lighthouse.errors import SceneError

    scene = file.scene
    layers = [(("uniforms",), scene.uniforms)]
    if i is not None:
        layers.append((("objects", i, "uniforms"), scene.objects[i].uniforms))
    merged: dict[str, GivenUniform] = {}
    for path, mapping in layers:
        for name, value in (mapping or {}).items():
            image = None
            if isinstance(value, str):
                try:
                    image = res.images.get(value, res.access(file))
                except SceneError as exc:
                    raise file.source.error(path + (name,), str(exc)) from None
            shown = tuple(value) if isinstance(value, list) else value
            merged[name] = GivenUniform(name, shown, path + (name,), image)
    return tuple(merged.values())
