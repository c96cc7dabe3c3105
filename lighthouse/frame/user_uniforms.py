"""The scene's ``uniforms:`` against the programs that run the user's GLSL, and their values packed.

Checked from the source text of each object's programs (the driver drops an unused uniform, so its
active set alone would call a declared one undeclared): a uniform given but declared by no user file
of the object's programs (of any object's, for the scene's own uniforms), or declared but neither
given nor initialised in the GLSL, or given a value of the wrong shape for its type, is a located
error. The values are packed for the uniforms the compiled program keeps, typed by the driver.
"""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np

from lighthouse.scene.resolve import Node, ResolvedScene
from lighthouse.scene.uniform_values import GivenUniform
from lighthouse.shaders.declarations import Declaration, user_declarations

# GL types of the uniforms a scene may give (moderngl's Uniform.gl_type).
GL_TYPES = {
    0x1406: "float",
    0x1404: "int",
    0x8B56: "bool",
    0x8B50: "vec2",
    0x8B51: "vec3",
    0x8B52: "vec4",
    0x8B5E: "sampler2D",
}
EXPECTED = {
    "float": "a number",
    "int": "an integer",
    "bool": "true or false",
    "vec2": "a list of 2 numbers",
    "vec3": "a list of 3 numbers",
    "vec4": "a list of 4 numbers",
    "sampler2D": "an image path",
}
USER_UNIT = 9  # the first texture unit of the user's samplers: the passes' own use 0 to 8


def shown_file(path: Path, scene: ResolvedScene) -> str:
    """A user file as the scene would name it: relative to the scene's folder where it is inside."""
    base = scene.file.base.resolve()
    return os.path.relpath(path, base) if base in path.parents else str(path)


def _shown(value) -> str:
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, tuple):
        return "[" + ", ".join(f"{v:g}" for v in value) + "]"
    return repr(value) if isinstance(value, str) else f"{value:g}"


def shape_problem(type_: str, value, array: bool = False) -> str | None:
    """Why ``value`` cannot be a ``type_`` uniform's (None: it can)."""
    if type_ not in EXPECTED or array:
        what = f"{type_}[]" if array else type_
        return f"{_a(what)}: uniforms: gives float, int, bool, vec2, vec3, vec4 and sampler2D uniforms"
    number = isinstance(value, (int, float)) and not isinstance(value, bool)
    ok = {
        "float": number,
        "int": number and float(value).is_integer(),
        "bool": isinstance(value, bool),
        "sampler2D": isinstance(value, str),
    }.get(type_)
    if ok is None:  # a vector
        ok = isinstance(value, tuple) and len(value) == int(type_[-1])
    return None if ok else f"expected {EXPECTED[type_]}, got {_shown(value)}"


def _a(type_: str) -> str:
    return f"an {type_}" if type_[0] in "aeiou" else f"a {type_}"


def _error(scene: ResolvedScene, where: tuple, message: str):
    return scene.file.source.error(where, message)


def check(scene: ResolvedScene, sources: dict[str, list]) -> None:
    """``sources``: each node's name -> the Assembled stages of its programs (text, not compiled)."""
    every: dict[str, Declaration] = {}
    for node in scene.nodes:
        declared = user_declarations(sources.get(node.name, []))
        every.update({k: v for k, v in declared.items() if k not in every})
        _check_node(scene, node, declared)
    for given in scene.uniforms:
        if given.name not in every:
            raise _error(scene, given.where, f"{given.name} is not declared in {_files(scene, sources)}")


def _files(scene: ResolvedScene, sources: dict[str, list]) -> str:
    files = {f for stages in sources.values() for s in stages for f in s.files if _is_user(f)}
    if not files:
        return "any GLSL of the scene (uniforms: are your own GLSL's: shading.glsl, --glsl or shaders:)"
    return " or ".join(sorted(shown_file(f, scene) for f in files))


def _is_user(path: Path) -> bool:
    from lighthouse.shaders import builtin_glsl_dir

    return builtin_glsl_dir().resolve() not in path.resolve().parents


def _check_node(scene: ResolvedScene, node: Node, declared: dict[str, Declaration]) -> None:
    given = {g.name: g for g in node.uniforms}
    for g in node.uniforms:
        d = declared.get(g.name)
        if d is None:
            if g.where[0] == "objects":  # the scene's own are checked against every object's
                files = " or ".join(sorted({shown_file(x.file, scene) for x in declared.values()}))
                raise _error(scene, g.where, f"{g.name} is not declared in {files or _own(node)}")
            continue
        problem = shape_problem(d.type, g.value, d.array)
        if problem is not None:
            where = shown_file(d.file, scene)
            raise _error(scene, g.where, f"{g.name} is {_a(d.type)} in {where}: {problem}")
    for name, d in declared.items():
        if name in given or d.default:
            continue
        raise _error(
            scene,
            _node_place(scene, node),
            f"{node.name}: {shown_file(d.file, scene)} declares uniform {d.type} {name}, which the scene "
            "does not give: add it to uniforms: (or give it a default in the GLSL: "
            f"uniform {d.type} {name} = ...;)",
        )


def _own(node: Node) -> str:
    return f"{node.name}'s GLSL (uniforms: are your own GLSL's: shading.glsl, --glsl or shaders:)"


def _node_place(scene: ResolvedScene, node: Node) -> tuple:
    """Where an object's missing uniform is reported: its uniforms:, the scene's, its model file's key."""
    src = scene.file.source
    i = node.index
    places = (
        ("objects", i, "uniforms"),
        ("uniforms",),
        ("objects", i, "shading", "glsl"),
        ("shading", "glsl"),
    )
    for path in places:
        if path in src.values or path in src.keys:
            return path
    return ("objects", i)


def pack(scene: ResolvedScene, node: Node, program, textures) -> tuple[list, list]:
    """(uniform, bytes) and (texture, unit) for each given uniform ``program`` keeps; a value whose
    shape the driver's type refuses is a located error (check() saw the declaration's type)."""
    values, bound = [], []
    unit = USER_UNIT
    for g in sorted(node.uniforms, key=lambda g: g.name):
        if g.name not in program:
            continue  # declared and dropped by the compiler, or declared by another object's program
        uniform = program[g.name]
        type_ = GL_TYPES.get(getattr(uniform, "gl_type", None), f"GL type {getattr(uniform, 'gl_type', '?')}")
        problem = shape_problem(type_, g.value, uniform.array_length > 1)
        if problem is not None:
            raise _error(scene, g.where, f"{g.name} is {_a(type_)} in the program: {problem}")
        if type_ == "sampler2D":
            units = int(textures.ctx.info["GL_MAX_TEXTURE_IMAGE_UNITS"])
            if unit >= units:
                raise _error(
                    scene,
                    g.where,
                    f"{g.name}: more images than this context's {units - USER_UNIT} sampler units",
                )
            bound.append((textures.albedo(g.image, "repeat"), unit))
            values.append((uniform, np.int32(unit).tobytes()))
            unit += 1
        elif type_ in ("int", "bool"):
            values.append((uniform, np.int32(g.value).tobytes()))
        else:
            values.append((uniform, np.asarray(g.value, np.float32).tobytes()))
    return values, bound


def images(scene: ResolvedScene) -> list:
    """The images the scene's uniforms sample (the texture cache keeps their textures)."""
    return [g.image for n in scene.nodes for g in n.uniforms if g.image is not None]


__all__ = ["GivenUniform", "check", "images", "pack", "shape_problem"]
